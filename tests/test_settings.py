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


# -- messages a newcomer can act on: one located line each, no traceback ---------------------------------------


def newcomer(tmp_path, monkeypatch, capsys, files, *args, verb="verify"):
    """Write a project (``files``: path -> text) and run ``litproof verify`` (or ``verb``) on it in this process."""
    from litproof import cli

    package = f"newcomer_{tmp_path.name.replace('-', '_')}"
    for name, text in files.items():
        path = tmp_path / name.format(package=package)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text.format(package=package))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    cache = ["--cache", str(tmp_path / "cache"), "--report", str(tmp_path / "r.json"), "--quiet"]
    try:
        status = cli.main([verb, *(cache if verb == "verify" else []), *args])
    finally:
        for name in [m for m in sys.modules if m.split(".")[0] == package]:
            del sys.modules[name]
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return status, err.strip().splitlines()


def project(chapter=CONTENT, mkdocs=MKDOCS):
    return {"mkdocs.yml": mkdocs, "{package}/__init__.py": "", "{package}/demo.py": chapter}


def test_zero_samples_in_mkdocs_yml_is_one_line_at_its_line(tmp_path, monkeypatch, capsys):
    status, err = newcomer(tmp_path, monkeypatch, capsys, project(mkdocs=MKDOCS + "      samples: 0\n"))
    assert status == 2
    assert err[-1] == (
        "mkdocs.yml:10: samples is 0: every PROVED claim must be confirmed at 8 numeric points at least; "
        "set samples: 8 or more (the default is 24)"
    )


def test_a_bad_setting_on_the_command_line_is_one_line(tmp_path, monkeypatch, capsys):
    status, err = newcomer(tmp_path, monkeypatch, capsys, project(), "--timeout", "-1")
    assert status == 2 and err[-1].startswith("the command line: timeout is -1.0: the time limit per claim")


def test_a_duplicate_id_is_one_line_at_both_places(tmp_path, monkeypatch, capsys):
    twice = CONTENT + 'c.claim("good", eq(x * 2, 2 * x + 0 * x + x - x), name="twice")\n'
    status, err = newcomer(tmp_path, monkeypatch, capsys, project(chapter=twice))
    assert status == 2 and len(err) == 2, err
    assert err[-1].endswith(
        "demo.py:7: duplicate id 'good' in chapter 'demo' (also at " + err[-1].split("(also at ")[1]
    )
    assert ":6)" in err[-1]


def test_a_name_litproof_lacks_suggests_the_nearest_export(tmp_path, monkeypatch, capsys):
    status, err = newcomer(
        tmp_path, monkeypatch, capsys, project(chapter=CONTENT.replace("Chapter, eq", "Chaptre, eq"))
    )
    assert status == 2 and err[-1].endswith("demo.py:1: litproof has no 'Chaptre'; did you mean Chapter, Shape?"), err


def test_content_importing_an_engine_module_is_a_located_error(tmp_path, monkeypatch, capsys):
    sneaky = "from litproof.model import eq as _eq\n" + CONTENT
    status, err = newcomer(tmp_path, monkeypatch, capsys, project(chapter=sneaky))
    assert status == 2 and "demo.py:1: imports litproof.model; the content imports only litproof itself" in err[-1]


def test_a_content_error_is_located_at_its_own_line(tmp_path, monkeypatch, capsys):
    status, err = newcomer(tmp_path, monkeypatch, capsys, project(chapter=CONTENT + "y = x / undefined_name\n"))
    assert status == 2 and err[-1].endswith("demo.py:7: NameError: name 'undefined_name' is not defined"), err


def test_an_unknown_id_on_the_command_line_and_on_a_page_gets_did_you_mean(tmp_path, monkeypatch, capsys):
    status, err = newcomer(tmp_path, monkeypatch, capsys, project(), "--only", "goood")
    assert status == 2 and err == ["litproof: no item 'goood'; did you mean good?"]
    files = {**project(), "docs/index.md": "# Demo\n\nText.\n\n```claim\ngod\n```\n"}  # the packaged words
    status, err = newcomer(tmp_path, monkeypatch, capsys, files, verb="pages")
    assert status == 1 and err == ["litproof: docs/index.md:6: unknown id 'god'; did you mean good?"], err


def test_the_page_check_refuses_a_numbered_claim_without_its_proof_in_words(tmp_path, monkeypatch, capsys):
    numbered = CONTENT.replace('name="square_of_successor"', 'name="square_of_successor", label="(1)"')
    assert numbered != CONTENT
    page = "# Demo\n\nText.\n\n```claim\ngood\n```\n"
    status, err = newcomer(
        tmp_path, monkeypatch, capsys, {**project(chapter=numbered), "docs/index.md": page}, verb="pages"
    )
    assert status == 1 and len(err) == 1 and err[0].startswith("litproof: docs/index.md:6: ") and "good" in err[0], err
    words = (
        '\n<div class="lp-words" data-for="good" markdown>\n'
        "Expand the square: the middle term is twice the product.\n</div>\n"
    )
    status, err = newcomer(
        tmp_path, monkeypatch, capsys, {**project(chapter=numbered), "docs/index.md": page + words}, verb="pages"
    )
    assert status == 0 and err == [], err


def test_a_missing_attribute_of_litproof_suggests_the_nearest_export():
    import pytest

    import litproof

    with pytest.raises(AttributeError, match="did you mean scalar"):
        litproof.scalr  # noqa: B018
