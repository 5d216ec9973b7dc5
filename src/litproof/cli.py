"""Command line: ``python -m litproof verify`` checks every claim and writes the report."""

from __future__ import annotations

import argparse
import difflib
import sys
import time
from pathlib import Path

from .library import Library
from .model import LibraryError
from .settings import Settings
from .verdict import Result
from .verify import failures, progress_bar, summary_table, write_report

__all__ = ["main"]


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="litproof", description="Check literate, verified derivations.")
    sub = parser.add_subparsers(dest="command", required=True)
    verify = sub.add_parser("verify", help="check every claim and write build/report.json")
    verify.add_argument("--package", help="the content package to import (default: mkdocs.yml's, else derivations)")
    verify.add_argument(
        "--only", nargs="*", metavar="ID", help="check only these ids (a derivation id checks all its steps)"
    )
    verify.add_argument("--chapter", help="check only the items of this chapter (its id, such as appendix-a)")
    verify.add_argument("--fresh", action="store_true", help="ignore the proof cache and re-check everything")
    verify.add_argument("--report", type=Path, default=Path("build/report.json"), help="where to write the report")
    verify.add_argument(
        "--cache", type=Path, help="the proof cache directory (default: proofs/ in mkdocs.yml's cache_dir)"
    )
    verify.add_argument("--timeout", type=float, help="time limit per claim, in seconds (default: 20)")
    verify.add_argument("--quiet", action="store_true", help="no progress bar")
    verify.add_argument(
        "--samples", type=int, help="numeric points each PROVED claim is confirmed at (default: 24, at least 8)"
    )
    pages = sub.add_parser("pages", help="render every page's blocks without MkDocs: a page mistake in seconds")
    pages.add_argument("--config", type=Path, default=Path("mkdocs.yml"), help="the MkDocs config of the pages")
    pdf = sub.add_parser("pdf", help="print the built site's chapters to one PDF (Chromium through Playwright)")
    pdf.add_argument(
        "--config", type=Path, default=Path("mkdocs.yml"), help="the MkDocs config whose nav orders the chapters"
    )
    pdf.add_argument("--site", type=Path, default=Path("site"), help="the built site")
    pdf.add_argument("--out", type=Path, default=Path("build/notes.pdf"), help="where to write the PDF")
    pdf.add_argument(
        "--report",
        type=Path,
        default=Path("build/report.json"),
        help="the report the site was built with; every badge of the site is compared with it before printing",
    )
    pdf.add_argument(
        "--chromium",
        default=None,
        help="the browser to print with (default: $LITPROOF_CHROMIUM, else chromium-headless-shell, else chromium)",
    )
    init = sub.add_parser("init", help="write a minimal project for another paper into DIR")
    init.add_argument("dir", type=Path, metavar="DIR", help="the new project's folder (new, or without its files)")
    init.add_argument("--title", help="the site's title (default: the folder's name)")
    return parser


def _init(args: argparse.Namespace) -> int:
    """Write the template project into ``args.dir`` and say what to run next."""
    from .scaffold import ScaffoldError, write_project

    title = args.title or args.dir.resolve().name.replace("-", " ").replace("_", " ").capitalize()
    try:
        written = write_project(args.dir, title)
    except ScaffoldError as exc:
        print(exc, file=sys.stderr)
        return 2
    print(f"init: wrote {len(written)} files into {args.dir}; next: cd {args.dir} && make verify site")
    return 0


def _pdf(args: argparse.Namespace) -> int:
    """Print the PDF edition and say how many pages it has and how long it took."""
    import shutil

    from .pdf import build_pdf, load_chapters
    from .sitecheck import site_problems
    from .words import load_strings

    _, config = load_chapters(args.config, args.site)
    options = config["plugins"]["litproof"].config
    wrong = site_problems(args.site, args.report, options.language)
    if wrong:
        for line in wrong[:20]:
            print(f"litproof: {line}", file=sys.stderr)
        more = f" ({len(wrong) - 20} more)" if len(wrong) > 20 else ""
        print(f"litproof pdf: {args.site} disagrees with {args.report}{more}; rebuild it: make site", file=sys.stderr)
        return 2
    strings = load_strings(options.strings, options.language)
    remember = Settings.load(Path.cwd(), config_file=args.config).pdf_pages
    result = build_pdf(args.config, args.site, args.out, strings, chromium=args.chromium, remember=remember)
    shutil.copy2(result.path, args.site / result.path.name)
    print(
        f"pdf: {result.path}: {result.pages} pages in {result.seconds:.1f} s ({result.passes} passes); "
        f"copied to {args.site / result.path.name}"
    )
    return 0


def _pages(args: argparse.Namespace) -> int:
    """Render every page's blocks without MkDocs; print each problem as one located line."""
    from .pagecheck import check_pages
    from .settings import plugin_options, site_options
    from .words import StringsError, load_strings

    start = time.perf_counter()
    settings = Settings.load(Path.cwd(), config_file=args.config)
    library = settings.library()
    site = site_options(args.config)
    options = plugin_options(args.config)
    try:  # the packaged words of the language, the project's file over them, every string checked
        strings = load_strings(options.get("strings"), str(options.get("language", "en")))
    except StringsError as exc:  # already one located line, "litproof: <file>:<line>: ..."
        print(exc, file=sys.stderr)
        return 1
    docs = Path(str(site.get("docs_dir", "docs")))
    problems = check_pages(
        library,
        strings,
        docs,
        str(site.get("exclude_docs") or ""),
        str(options.get("language", "en")),
        proof_words=bool(options.get("proof_words", True)),
    )
    for problem in problems:
        print(f"litproof: {problem}", file=sys.stderr)
    pages = len(list(docs.rglob("*.md")))
    print(f"pages: {pages} pages, {len(problems)} problems, {time.perf_counter() - start:.1f} s")
    return 1 if problems else 0


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status. A broken rule or setting is one located line each."""
    args = _parser().parse_args(argv)
    verb = {"pdf": _pdf, "init": _init}.get(args.command)
    if verb is not None:
        return verb(args)
    try:
        return _pages(args) if args.command == "pages" else _verify(args)
    except LibraryError as exc:  # SettingsError too
        print(f"litproof: the content or its settings break the library's rules:\n{exc}", file=sys.stderr)
        return 2


def _verify(args: argparse.Namespace) -> int:
    """Check every claim (or ``--only``, ``--chapter``), print the summary, write the report."""
    cache = args.cache.resolve() if args.cache is not None else None
    settings = Settings.load(
        Path.cwd(),
        package=args.package,
        proof_cache=cache,
        fresh=args.fresh or None,
        timeout=args.timeout,
        samples=args.samples,
    )
    library = settings.library()
    problems = _content_problems(library)
    if problems:
        print("litproof: the content breaks the library's rules:\n" + "\n".join(problems), file=sys.stderr)
        return 2
    verifier = settings.verifier(library)
    start = time.perf_counter()
    only = args.only
    if only is not None and not only:
        print("litproof: --only needs at least one id", file=sys.stderr)
        return 2
    if args.chapter is not None and (not args.chapter or only):
        print("litproof: --chapter needs a chapter id, and cannot be combined with --only", file=sys.stderr)
        return 2
    if args.chapter:
        only = [i.id for i in library if i.chapter == args.chapter]
        if not only:
            print(
                f"no chapter {args.chapter!r}; chapters: {', '.join(ch.id for ch in library.chapters)}", file=sys.stderr
            )
            return 2
    if only:
        unknown = [id for id in only if id not in library.items]
        if unknown:
            for id in unknown:
                near = difflib.get_close_matches(id, list(library.items), n=3, cutoff=0.5)
                hint = f"; did you mean {', '.join(near)}?" if near else ""
                print(f"litproof: no item {id!r}{hint}", file=sys.stderr)
            return 2
    results = verifier.run(ids=only, progress=None if args.quiet else progress_bar())
    seconds = time.perf_counter() - start
    if not only:
        write_report(library, results, args.report, seconds)
    return _finish(args, settings.package, library, results, only, seconds)


def _finish(
    args: argparse.Namespace,
    package: str,
    library: Library,
    results: dict[str, Result],
    only: list[str] | None,
    seconds: float,
) -> int:
    """Print the summary and the reading table's contradicted rows; return the exit status."""
    print(summary_table(library, results, seconds))
    if not only:
        print(f"report: {args.report}")
    rows = [] if only else _status_problems(package, library, results)
    for line in rows:
        print(f"litproof: {line}", file=sys.stderr)
    return 1 if failures(library, results) or rows else 0


def _status_problems(package: str, library: Library, results: dict[str, Result]) -> list[str]:
    """Return the reading table's rows whose status this run's verdicts contradict (none without a table)."""
    from .numbering import package_verdict_problems

    return package_verdict_problems(package, library.items, {id: r.verdict.value for id, r in results.items()})


def _content_problems(library: Library) -> list[str]:
    """Return what is wrong with the content before anything is checked (ranges); warn of unrelated departures."""
    from .coverage import coverage_problems
    from .numbering import departure_problems

    for line in departure_problems(library.items, library.direct_dependencies):  # a warning: it can misjudge
        print(f"warning: {line}", file=sys.stderr)
    return coverage_problems(library)


if __name__ == "__main__":
    raise SystemExit(main())
