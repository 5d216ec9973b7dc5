site_name: "On the fundamental matrix: a verified reading"
site_description: "Course notes on the pinhole camera and the fundamental matrix, in which every displayed identity is a checked SymPy object."
docs_dir: docs
site_dir: site
use_directory_urls: true
strict: true
exclude_docs: |
  strings/
  vectors/*.md
# the per-chapter dependency graphs are reached from the whole paper's graph, not from the nav
not_in_nav: |
  graphs/*.md
theme:
  name: material
  font: false
  features:
    - navigation.sections
    - navigation.footer
    - content.code.copy
    - search.highlight
  # Light and dark follow the reader's system setting; the toggle overrides it.
  palette:
    - media: "(prefers-color-scheme: light)"
      scheme: default
      primary: indigo
      accent: indigo
      toggle:
        icon: material/weather-night
        name: Dark mode
    - media: "(prefers-color-scheme: dark)"
      scheme: slate
      primary: indigo
      accent: indigo
      toggle:
        icon: material/weather-sunny
        name: Light mode
nav:
  - Home: index.md
  - "1. The pinhole camera": pinhole.md
  - "2. Two cameras": fundamental.md
  - "3. The first method": first-method.md
  - "4. The second method": second-method.md
  - "5. Epipolar geometry": epipolar.md
  - "For implementers": implementers.md
  - "Appendix A. The Levi-Civita symbol": appendix-a.md
  - "Errata": errata.md
  - "The paper, sentence by sentence": reading.md
  - References: references.md
  - "Using litproof for another paper": another-paper.md
markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.details
  # the claim, vocabulary, figure, table and timing blocks are superfences custom fences;
  # the litproof plugin registers them, so they work wherever a fence works
  - pymdownx.superfences
  - pymdownx.highlight:
      use_pygments: true
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
plugins:
  - search
  - litproof:
      package: derivations
      # the words litproof prints are its packaged English defaults; this file holds the paper's own
      language: en
      strings: docs/strings/en.yml
      node_modules: node_modules
      cache_dir: build/cache
      report: build/report.json
# `mkdocs serve` rebuilds when the chapters' mathematics changes, not only the Markdown.
watch:
  - derivations
validation:
  anchors: warn
