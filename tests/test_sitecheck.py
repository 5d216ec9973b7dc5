"""The built site is compared with its report before anything reads it (issue 19, hole 34).

``litproof pdf`` (which ``make pdf`` runs) prints ``site/`` as it finds it; a badge
flipped after the build, or a site older than the report, must stop it with the
page and line. :func:`litproof.sitecheck.site_problems` does the comparison.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from test_mkdocs_plugin import MD_IN_HTML, WORDS, _site

from litproof.sitecheck import site_problems

pytestmark = pytest.mark.site  # each test reads one tiny site, built once

PAGE = "# Tiny\n\n```claim\ngood\n```\n" + WORDS  # a numbered claim is argued in words beside its block


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    """A tiny site built once, with its report (a definition and a proved claim)."""
    root = tmp_path_factory.mktemp("sitecheck")
    with pytest.MonkeyPatch.context() as monkeypatch:
        monkeypatch.chdir(root)
        assert _site(root, PAGE, monkeypatch, markdown_extensions=MD_IN_HTML) is None
    return root


def copy(built: Path, tmp_path: Path) -> tuple[Path, Path]:
    shutil.copytree(built / "site", tmp_path / "site")
    shutil.copy2(built / "build" / "report.json", tmp_path / "report.json")
    return tmp_path / "site", tmp_path / "report.json"


def test_an_untouched_site_agrees_with_its_report(built):
    assert site_problems(built / "site", built / "build" / "report.json") == []


def edit(path: Path, old: str, new: str) -> int:
    text = path.read_text(encoding="utf-8")
    assert old in text, old
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return text[: text.index(old)].count("\n") + 1


@pytest.mark.parametrize(
    ("old", "new", "what"),
    [
        (  # as the hostile tester did, the other way round: class and word flipped
            'lp-badge lp-badge-proved">PROVED',
            'lp-badge lp-badge-refuted">REFUTED',
            "the badge of good is 'refuted' saying 'REFUTED'; the report's verdict is PROVED",
        ),
        (  # the word alone
            'lp-badge lp-badge-proved">PROVED',
            'lp-badge lp-badge-proved">UNKNOWN',
            "the badge of good is 'proved' saying 'UNKNOWN'",
        ),
        ("lp-status-proved", "lp-status-refuted", "good is shown with status refuted, the report says proved"),
    ],
)
def test_soundness_a_badge_tampered_after_the_build_is_located(built, tmp_path, old, new, what):
    site, report = copy(built, tmp_path)
    line = edit(site / "index.html", old, new)
    problems = site_problems(site, report)
    assert any(p.startswith(f"site/index.html:{line}: ") and what in p for p in problems), problems


def test_soundness_a_site_older_than_its_report_is_located(built, tmp_path):
    """The hostile tester's flip, seen from the report: it says REFUTED where the site shows PROVED."""
    site, report = copy(built, tmp_path)
    data = json.loads(report.read_text(encoding="utf-8"))
    entry = next(e for e in data["items"] if e["id"] == "good")
    entry["verdict"] = "REFUTED"
    report.write_text(json.dumps(data), encoding="utf-8")
    problems = site_problems(site, report)
    assert any("the badge of good is 'proved' saying 'PROVED'; the report's verdict is REFUTED" in p for p in problems)


def test_soundness_litproof_pdf_refuses_a_tampered_site_before_printing(built, tmp_path, monkeypatch, capsys):
    from litproof import cli

    site, _ = copy(built, tmp_path)
    shutil.copy2(built / "mkdocs.yml", tmp_path / "mkdocs.yml")
    shutil.copytree(built / "docs", tmp_path / "docs")
    line = edit(site / "index.html", 'lp-badge lp-badge-proved">PROVED', 'lp-badge lp-badge-refuted">REFUTED')
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("litproof.pdf.build_pdf", lambda *a, **k: pytest.fail("printed a tampered site"))
    status = cli.main(["pdf", "--config", "mkdocs.yml", "--site", "site", "--report", "report.json"])
    err = capsys.readouterr().err
    assert status == 2 and f"site/index.html:{line}: the badge of good" in err, err
