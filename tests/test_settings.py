"""One Settings object for the CLI, the MkDocs plugin and the pytest plugin."""

from __future__ import annotations

import sys
from pathlib import Path

from litproof.settings import Settings

pytest_plugins = ["pytester"]

CONTENT = """from litproof import Chapter, eq
from sympy import Symbol

x = Symbol("x")
c = Chapter("demo")
c.claim("good", eq((x + 1) ** 2, x**2 + 2 * x + 1), name="square_of_successor")
"""

MKDOCS = """site_name: x
markdown_extensions:
  - pymdownx.emoji:
      emoji_index: !!python/name:material.extensions.emoji.twemoji
plugins:
  - search
  - litproof:
      package: {package}
      cache_dir: elsewhere/cache
"""


def test_settings_come_from_mkdocs_yml_then_the_environment_then_overrides(tmp_path, monkeypatch):
    (tmp_path / "mkdocs.yml").write_text(MKDOCS.format(package="content"))
    monkeypatch.delenv("LITPROOF_FRESH", raising=False)
    s = Settings.load(tmp_path)
    assert (s.package, s.cache_dir, s.fresh) == ("content", tmp_path.resolve() / "elsewhere/cache", False)
    assert s.proofs == s.cache_dir / "proofs" and s.figures == s.cache_dir / "figures"
    assert Settings.load(tmp_path, proof_cache=tmp_path / "p", fresh=None).proofs == tmp_path / "p"
    monkeypatch.setenv("LITPROOF_FRESH", "1")
    assert Settings.load(tmp_path).fresh is True


def test_without_mkdocs_yml_the_defaults_hold(tmp_path, monkeypatch):
    monkeypatch.delenv("LITPROOF_FRESH", raising=False)
    s = Settings.load(tmp_path)
    assert (s.package, s.cache_dir, s.fresh, s.timeout) == (
        "derivations",
        tmp_path.resolve() / "build/cache",
        False,
        20.0,
    )


def test_the_root_goes_on_sys_path_once(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "path", list(sys.path))
    s = Settings.load(tmp_path)
    s.put_root_on_path()
    s.put_root_on_path()
    assert sys.path.count(str(tmp_path.resolve())) == 1


def test_the_pytest_plugin_uses_mkdocs_yml_cache_dir(pytester, monkeypatch):
    # pytest runs in this process; the package has a name of its own, as in test_pytest_plugin.py
    monkeypatch.delenv("LITPROOF_FRESH", raising=False)
    pytester.makefile(".yml", mkdocs=MKDOCS.format(package="cached"))
    pytester.makeini("[pytest]\nlitproof_package = cached\n")
    pkg = pytester.mkpydir("cached")
    (pkg / "ch.py").write_text(CONTENT)
    result = pytester.runpytest_inprocess("cached", "-q")
    result.assert_outcomes(passed=1)
    assert list(Path(pytester.path, "elsewhere", "cache", "proofs").glob("*.json"))
    assert not Path(pytester.path, "build").exists()
