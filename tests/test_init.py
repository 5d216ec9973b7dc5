"""Another paper in one command: ``litproof init DIR``, the packaged words, CSS and JS.

The site test runs the real command line into a temporary folder, then the new
project's own ``litproof verify`` and ``mkdocs build --strict`` (this repository's
venv and MathJax, by a symlink to node_modules), and reads what they wrote: the
report's verdicts, the built page's badges and math, the packaged stylesheets.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from importlib import resources
from pathlib import Path

import pytest
import yaml

from litproof.words import REQUIRED, StringsError, defaults_file, languages, load_strings

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
PACKAGE = resources.files("litproof")
#: words of this paper, and of no paper in general, that the engine's defaults must not hold
PAPER_WORDS = (
    "camera",
    "epipol",
    "fundamental",
    "pinhole",
    "levi",
    "civita",
    "homograph",
    "rank k",
    "quaternion",
    "pixel",
)


def run(args: list[str], cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    """Run a command of this venv in ``cwd``, as a user would from a shell there."""
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1", "PATH": f"{BIN}{os.pathsep}{os.environ['PATH']}"}
    return subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout, check=False)


def init(tmp_path: Path, *extra: str) -> tuple[Path, subprocess.CompletedProcess[str]]:
    target = tmp_path / "another-paper"
    return target, run([sys.executable, "-m", "litproof", "init", str(target), *extra], cwd=tmp_path)


# -- the words: packaged defaults per language, a project's own over them -------------------------------------


def test_every_packaged_language_has_exactly_the_keys_the_engine_formats():
    for language in languages():
        words = load_strings(language=language)  # also holds every string to its fields
        extra = sorted(set(words) - set(REQUIRED))
        assert not extra, f"{defaults_file(language)}: strings nothing prints: {', '.join(extra)}"
    assert "en" in languages()


def test_the_default_words_hold_no_paper_prose():
    path = defaults_file("en")
    found = [
        f"{path}:{n}: {word!r} in {line.split(':')[0]}"
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        for word in PAPER_WORDS
        if not line.startswith("#") and word in line.lower()
    ]
    assert not found, "the engine's defaults speak of one paper:\n" + "\n".join(found)


def test_a_project_file_overrides_defaults_and_a_mistyped_key_is_located(tmp_path):
    own = tmp_path / "en.yml"
    own.write_text("# ours\nproof: Why\n", encoding="utf-8")
    words = load_strings(own)
    assert words["proof"] == "Why" and words["where"] == "where"
    own.write_text("# ours\nproof: Why\nprovded: if\n", encoding="utf-8")
    with pytest.raises(
        StringsError, match=rf"{re.escape(str(own))}:3: no string 'provded' to override; did you mean 'provided'"
    ):
        load_strings(own)
    own.write_text("# ours\nproof: Why\nproved: SHOWN\n", encoding="utf-8")
    with pytest.raises(StringsError, match=rf"{re.escape(str(own))}:3: 'proved' is a verdict word"):
        load_strings(own)
    with pytest.raises(StringsError, match=r"no default strings for the language 'xx'; litproof ships en"):
        load_strings(language="xx")


def test_this_papers_strings_override_only_engine_keys():
    own = yaml.safe_load((ROOT / "docs" / "strings" / "en.yml").read_text(encoding="utf-8"))
    defaults = load_strings()
    assert set(own) <= set(defaults)
    assert all(own[k] != defaults[k] for k in own), "an override that says what the default says"


# -- the CSS and JS: package data the plugin adds itself -------------------------------------------------------


def test_the_repository_lists_no_packaged_asset_and_keeps_no_copy():
    from litproof.mkdocs_plugin import ASSETS

    config = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    for url in ASSETS:
        name = url.rsplit("/", 1)[1]
        assert name not in config, f"mkdocs.yml lists {name}, which the plugin adds itself"
        assert not (ROOT / "docs" / "assets" / name).exists(), f"docs/assets/{name} copies litproof/assets/{name}"
        assert (PACKAGE / "assets" / name).is_file()


def test_the_plugin_lists_its_assets_before_the_projects_own_and_once():
    from types import SimpleNamespace

    from litproof.mkdocs_plugin import add_assets

    config = SimpleNamespace(extra_css=["mine.css", "assets/litproof/errata.css"], extra_javascript=["mine.js"])
    add_assets(config)  # type: ignore[arg-type]
    assert config.extra_css == [
        "assets/mathjax-svg.css",
        "assets/litproof/litproof.css",
        "mine.css",
        "assets/litproof/errata.css",
    ]
    assert [str(s) for s in config.extra_javascript] == ["assets/litproof/ledger.js", "mine.js"]


def test_the_templates_lock_is_this_repositorys_for_what_it_installs():
    ours = json.loads((ROOT / "package-lock.json").read_text(encoding="utf-8"))["packages"]
    lock = json.loads((PACKAGE / "template" / "package-lock.json").read_text(encoding="utf-8"))
    manifest = json.loads((PACKAGE / "template" / "package.json").read_text(encoding="utf-8"))
    assert lock["packages"][""]["dependencies"] == manifest["dependencies"]
    for name, entry in lock["packages"].items():
        if name:
            assert entry == ours[name], f"template lock's {name} differs from package-lock.json's"
    needed = {f"node_modules/{d}" for d in manifest["dependencies"]}
    needed |= {
        f"node_modules/{d}"
        for e in lock["packages"].values()
        for d in e.get("dependencies", {})
        if e is not lock["packages"][""]
    }
    assert needed == set(lock["packages"]) - {""}
    for package in ("mathjax", "@viz-js/viz"):  # what the build needs: formulas and the dependency graphs
        assert package in manifest["dependencies"]


# -- litproof init ---------------------------------------------------------------------------------------------


def test_init_refuses_a_folder_that_holds_its_files(tmp_path):
    target, first = init(tmp_path)
    assert first.returncode == 0, first.stderr
    (target / "docs" / "square.md").write_text("mine\n", encoding="utf-8")
    _, again = init(tmp_path)
    assert again.returncode == 2
    assert f"{target / '.gitignore'} exists" in again.stderr and "Traceback" not in again.stderr
    assert (target / "docs" / "square.md").read_text(encoding="utf-8") == "mine\n"


@pytest.mark.site
def test_init_writes_a_project_that_verifies_and_builds(tmp_path):
    target, done = init(tmp_path, "--title", 'A "second" paper')
    assert done.returncode == 0, done.stderr
    assert re.search(r"wrote \d+ files", done.stdout)
    (target / "node_modules").symlink_to(ROOT / "node_modules")

    lint = run([str(BIN / "ruff"), "format", "--check", "derivations"], cwd=target)
    assert lint.returncode == 0, lint.stdout + lint.stderr
    verified = run([str(BIN / "litproof"), "verify", "--quiet"], cwd=target)
    assert verified.returncode == 0, verified.stdout + verified.stderr
    report = json.loads((target / "build" / "report.json").read_text(encoding="utf-8"))
    verdicts = {i["id"]: i["verdict"] for i in report["items"]}
    assert verdicts["def-s"] == "DEFINED"
    assert verdicts["square-of-sum"] == "PROVED"
    assert verdicts["square-of-sum-naive"] == "REFUTED"
    assert verdicts["square-of-s"] == "PROVED"
    assert {"square-of-s/step-1", "square-of-s/step-2"} <= set(verdicts)

    built = run([str(BIN / "mkdocs"), "build", "--strict"], cwd=target)
    assert built.returncode == 0, built.stderr
    noise = [
        line
        for line in built.stderr.splitlines()
        if not re.match(r"INFO\s+-\s+(Cleaning|Building|Documentation)", line)
    ]
    assert not noise, "\n".join(noise)
    site = target / "site"
    page = (site / "square" / "index.html").read_text(encoding="utf-8")
    assert "<title>" in page and 'A "second" paper' in page.replace("&quot;", '"')
    for id in ("square-of-sum", "square-of-sum-naive", "square-of-s"):
        assert f'id="{id}"' in page, f"square.md shows no block {id}"
    assert "PROVED" in page and "REFUTED" in page and "<svg" in page
    assert "Counterexample" in page
    for url in (
        "assets/mathjax-svg.css",
        "assets/litproof/litproof.css",
        "assets/litproof/errata.css",
        "assets/litproof/ledger.js",
    ):
        assert f"../{url}" in page, f"the page does not link {url}"
        assert (site / url).is_file()
        if "litproof/" in url:
            assert (site / url).read_bytes() == (PACKAGE / "assets" / url.rsplit("/", 1)[1]).read_bytes()
    assert (site / "claims" / "index.html").is_file() and (site / "graphs" / "index.html").is_file()


@pytest.mark.slow
def test_the_templates_lock_installs_offline(tmp_path):
    for name in ("package.json", "package-lock.json"):
        (tmp_path / name).write_bytes((PACKAGE / "template" / name).read_bytes())
    done = run(["npm", "ci", "--offline", "--no-audit", "--no-fund", "--loglevel=error"], cwd=tmp_path, timeout=600)
    assert done.returncode == 0, done.stderr
    for package in ("mathjax", "@mathjax/mathjax-newcm-font", "@viz-js/viz"):
        assert (tmp_path / "node_modules" / package / "package.json").is_file(), package
