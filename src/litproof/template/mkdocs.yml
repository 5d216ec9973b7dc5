site_name: ${title_yaml}
docs_dir: docs
site_dir: site
strict: true
# the per-chapter dependency graphs are reached from the whole paper's graph, not from the nav
not_in_nav: |
  graphs/*.md
theme:
  name: material
  font: false
  features:
    - navigation.sections
    - search.highlight
nav:
  - Home: index.md
  - "1. The square of a sum": square.md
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
  # litproof's blocks (claim, vocabulary, ...) are superfences custom fences; the plugin registers them
  - pymdownx.superfences
plugins:
  - search
  - litproof:
      package: derivations
      # the words litproof prints are its packaged defaults in this language;
      # a YAML file of your paper's own words may override some of them:
      language: en
      # strings: docs/strings/en.yml
      node_modules: node_modules
      cache_dir: build/cache
      report: build/report.json
# `mkdocs serve` rebuilds when the chapters' mathematics changes, not only the Markdown
watch:
  - derivations
validation:
  anchors: warn
