"""Run the checker over a library, with a cache, and write the report.

Explanation
===========
:class:`Verifier` checks every claim and every derivation step of a
:class:`~litproof.library.Library`. A result is cached under the sha256 of
canonical JSON over the claim, everything it depends on, the engine version
and the SymPy version, so an unchanged claim is never proved twice and a
changed definition re-checks exactly its dependents. ``use_cache=False`` is
the one switch that forces a full re-check. After a full run, cache entries
that no item used are pruned.

:func:`write_report` writes ``build/report.json``; :func:`summary_table`
formats the counts per verdict, the total time and the slowest items.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import multiprocessing
import os
import random
import sys
import time
from collections import Counter
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import sympy

from ._files import write_atomically
from ._version import __version__
from .checker import (
    MIN_SAMPLES,
    WALK_ABOVE,
    Result,
    Verdict,
    aggregate,
    check_claim,
    cited,
    expected_verdict,
    reconfirm,
)
from .library import Library
from .model import Claim, Derivation, Item

__all__ = ["ProofCache", "Verifier", "failures", "progress_bar", "summary_table", "write_report"]


#: The cache directory when neither mkdocs.yml nor the command line names one (relative to the project root).
DEFAULT_CACHE_DIR = Path("build/cache")


#: Where the import walk starts: the checker, whose imports are everything that can change a verdict.
#: (The library, the printer and the pages are not among them: editing them leaves the cache warm.)
ENGINE_ROOTS = ("checker",)


def _module_file(directory: Path, name: str) -> Path | None:
    """Return the file of module ``name`` (dotted, relative to the package) below ``directory``, if there is one."""
    parts = [p for p in name.split(".") if p]
    for f in (directory.joinpath(*parts).with_suffix(".py"), directory.joinpath(*parts, "__init__.py")):
        if parts and f.is_file():
            return f
    return directory / "__init__.py" if not parts else None


def _statements(tree: ast.AST) -> Iterator[ast.AST]:
    """Yield every statement of a module, in functions, classes and blocks too (an import is always a statement)."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        if isinstance(node, ast.If) and _type_checking(node.test):  # never runs: it cannot change a verdict
            stack.extend(node.orelse)
            continue
        for name in ("body", "orelse", "finalbody", "handlers", "cases"):
            stack.extend(child for child in getattr(node, name, ()) if isinstance(child, ast.AST))


def _type_checking(test: ast.expr) -> bool:
    """Return True for ``TYPE_CHECKING`` or ``typing.TYPE_CHECKING``, the test of imports for the type checker only."""
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imported(directory: Path, name: str, tree: ast.AST, is_package: bool) -> set[str]:
    """Return the package's modules that module ``name`` imports anywhere (in functions too)."""
    parts = name.split(".") if name != "__init__" else []
    package = parts if is_package else parts[:-1]
    out: set[str] = set()
    for node in _statements(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the module's own package, one level up per further dot
                if node.level - 1 > len(package):
                    continue
                base = package[: len(package) - (node.level - 1)]
                target = [*base, *(node.module.split(".") if node.module else [])]
            elif node.module == "litproof" or (node.module or "").startswith("litproof."):
                target = node.module.split(".")[1:]  # type: ignore[union-attr]
            else:
                continue
            out.add(".".join(target) or "__init__")
            out.update(".".join([*target, a.name]) for a in node.names)  # ``from . import x``: x may be a module
        elif isinstance(node, ast.Import):
            out.update(a.name.split(".", 1)[1] for a in node.names if a.name.startswith("litproof."))
    return {m for m in out if _module_file(directory, m) is not None}


def engine_files(directory: Path) -> list[Path]:
    """Return the engine's files a verdict can depend on: what :data:`ENGINE_ROOTS` import, directly or not.

    The set is found by walking the import statements of the modules
    themselves (function-level imports included, ``if TYPE_CHECKING:`` blocks
    not), never kept as a list: a new module the checker imports is covered
    the moment it is imported. Modules the checker does not reach (printing,
    render, mathjax, pdf, the library's loading and validation, the MkDocs
    plugin, ...) are not: editing them cannot change a verdict, so it leaves
    the cache warm.
    """
    seen: dict[str, Path] = {}
    todo = list(ENGINE_ROOTS)
    while todo:
        name = todo.pop()
        f = _module_file(directory, name)
        if name in seen or f is None:
            continue
        seen[name] = f
        todo.extend(_imported(directory, name, ast.parse(f.read_text(encoding="utf-8")), f.name == "__init__.py"))
        todo.extend(".".join(name.split(".")[:n]) for n in range(1, name.count(".") + 1))  # its packages run too
    return sorted(set(seen.values()))


def package_digest(directory: Path) -> str:
    """Return a sha256 over the name and bytes of every engine file below ``directory`` (:func:`engine_files`)."""
    digest = hashlib.sha256()
    for f in engine_files(directory):
        digest.update(str(f.relative_to(directory)).encode() + b"\0" + f.read_bytes() + b"\0")
    return digest.hexdigest()


@functools.lru_cache(maxsize=1)
def engine_digest() -> str:
    """Return the engine version and a hash of every module a verdict can depend on (:func:`engine_files`)."""
    return f"{__version__}+{package_digest(Path(__file__).parent)[:12]}"


def settings_key(samples: int) -> dict[str, Any]:
    """Return the checker settings a verdict depends on (a changed setting re-checks everything)."""
    return {"samples": samples, "min_samples": MIN_SAMPLES, "walk_above": WALK_ABOVE}


def cache_meta(library: Library, claim: Claim, samples: int) -> dict[str, Any]:
    """Return what a cache entry must record, and match, to be served: fingerprint, engine, SymPy, settings."""
    return {
        "engine": engine_digest(),
        "sympy": sympy.__version__,
        "fingerprint": library.fingerprint(claim),
        "settings": settings_key(samples),
    }


def cache_key(library: Library, claim: Claim, samples: int = 24, meta: dict[str, Any] | None = None) -> str:
    """Return the cache key of a claim: the sha256 of its :func:`cache_meta`."""
    meta = meta if meta is not None else cache_meta(library, claim, samples)
    return hashlib.sha256(json.dumps(meta, sort_keys=True).encode()).hexdigest()


@dataclass
class ProofCache:
    """Results on disk, one JSON file per cache key.

    An entry records the key, the fingerprint, the engine digest, the SymPy
    version and the settings it was made under; :meth:`get` serves it only
    when every one of them matches. What it serves is still only a candidate:
    the :class:`Verifier` re-confirms it with the numeric evaluator first.
    """

    directory: Path
    used: set[str] = field(default_factory=set)

    def get(self, key: str, meta: dict[str, Any] | None = None) -> Result | None:
        """Return the cached result for ``key`` when its recorded metadata match ``meta``."""
        return self.lookup(key, meta)[0]

    def lookup(self, key: str, meta: dict[str, Any] | None = None) -> tuple[Result | None, str | None]:
        """Return the cached result for ``key`` when it may be served, else None and why the entry was dropped.

        No entry is no reason; an entry under ``key`` that is unreadable, records
        another key, other metadata (fingerprint, engine digest, SymPy version,
        settings) or a verdict that is never cached is dropped, and said to be.
        """
        path = self.directory / f"{key}.json"
        self.used.add(key)
        if not path.exists():
            return None, None
        try:
            entry = json.loads(path.read_text())
            if entry.get("key") != key:
                return None, f"the entry filed under its key records another key, {str(entry.get('key'))[:12]}"
            if meta is not None and entry.get("meta") != meta:
                return None, "the entry's " + _mismatch(entry.get("meta"), meta)
            result = Result.from_json(entry["result"])
        except (ValueError, TypeError, KeyError, AttributeError) as exc:
            return None, f"the entry cannot be read ({type(exc).__name__}: {exc})"
        if result.verdict not in {Verdict.PROVED, Verdict.REFUTED}:
            return None, f"the entry records {result.verdict.value}, which is never cached"
        result.cached = True
        result.cache_rejected = None
        return result, None

    def put(self, key: str, result: Result, meta: dict[str, Any] | None = None) -> None:
        """Store ``result`` under ``key``, with the metadata it was made under."""
        self.directory.mkdir(parents=True, exist_ok=True)
        self.used.add(key)
        entry = {"key": key, "meta": meta, "result": result.to_json()}
        write_atomically(self.directory / f"{key}.json", json.dumps(entry, sort_keys=True))

    def prune(self, engine: str | None = None) -> int:
        """Delete entries that this run did not use, except those of the previous engine digest; return how many.

        With ``engine`` (this run's digest), the cache remembers the digests it was
        pruned under (``digests.json``, oldest first). An entry of the digest before
        this one is kept, used or not, so that reverting an engine edit finds its
        entries warm: an edit and its revert cost one cold run, not two. An unused
        entry of this digest or of an older one is deleted. Without ``engine``,
        every unused entry is.
        """
        if not self.directory.exists():
            return 0
        keep: set[str] = set()
        if engine is not None:
            history = self._digests()
            if not history or history[-1] != engine:
                history.append(engine)
            keep = {d for d in history[-2:] if d != engine}
            write_atomically(self.directory / DIGESTS_FILE, json.dumps(history[-2:]))
        removed = 0
        for path in self.directory.glob("*.json"):
            if path.name == DIGESTS_FILE or path.stem in self.used:
                continue
            if keep and _engine_of(path) in keep:
                continue
            path.unlink()
            removed += 1
        return removed

    def _digests(self) -> list[str]:
        """Return the engine digests this cache was pruned under, oldest first ([] when unreadable)."""
        try:
            history = json.loads((self.directory / DIGESTS_FILE).read_text())
        except (OSError, ValueError):
            return []
        return [str(d) for d in history] if isinstance(history, list) else []


#: the file, beside the entries, that names the engine digests the cache was pruned under
DIGESTS_FILE = "digests.json"


def _engine_of(path: Path) -> str | None:
    """Return the engine digest an entry was made under, or None when it cannot be read."""
    try:
        meta = json.loads(path.read_text()).get("meta")
    except (OSError, ValueError, AttributeError):
        return None
    return meta.get("engine") if isinstance(meta, dict) else None


def _mismatch(recorded: Any, wanted: dict[str, Any]) -> str:
    """Say which recorded metadata differ from this run's, with both values (a fingerprint shortened)."""
    recorded = recorded if isinstance(recorded, dict) else {}
    out = []
    for field_ in sorted(set(wanted) | set(recorded)):
        old, new = recorded.get(field_), wanted.get(field_)
        if old != new:
            shown = [str(v)[:16] if field_ == "fingerprint" else json.dumps(v, sort_keys=True) for v in (old, new)]
            out.append(f"{field_} is {shown[0]}, this run's {shown[1]}")
    return "; ".join(out) or "metadata differ"


ProgressFn = Callable[[int, int, str], None]


def progress_bar(stream: TextIO = sys.stderr, width: int = 30) -> ProgressFn:
    """Return a callback that draws a one-line progress bar on ``stream``."""
    tty = stream.isatty()
    shown = {"last": -1}

    def draw(done: int, total: int, label: str) -> None:
        filled = int(width * done / max(total, 1))
        if not tty and done != total:  # a log gets one line, at the end; a terminal gets the moving bar
            return
        shown["last"] = filled
        start, end = ("\r", "") if tty else ("", "\n")
        stream.write(f"{start}[{'#' * filled}{'.' * (width - filled)}] {done:>3}/{total} {label[:40]:<40}{end}")
        if done == total and tty:
            stream.write("\n")
        stream.flush()

    return draw


@dataclass
class Verifier:
    """Check a library's claims and derivations, using a proof cache."""

    library: Library
    cache_dir: Path = DEFAULT_CACHE_DIR / "proofs"  # front ends take it from :class:`~litproof.settings.Settings`
    use_cache: bool = True
    timeout: float | None = 20.0
    samples: int = 24
    jobs: int | None = None
    warnings: list[str] = field(default_factory=list)
    #: the claims whose cache entry this run dropped, by id, with why (also in each result's ``cache_rejected``)
    rejected: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.samples < MIN_SAMPLES:
            raise ValueError(
                f"samples={self.samples}: every PROVED claim must be confirmed at {MIN_SAMPLES} numeric points at least"
            )

    def units(self, ids: Iterable[str] | None = None) -> list[tuple[Item, list[Claim]]]:
        """Return the items to check, each with the claims that decide it."""
        wanted = set(ids) if ids is not None else None
        out: list[tuple[Item, list[Claim]]] = []
        for item in self.library:
            if wanted is not None and item.id not in wanted:
                continue
            if isinstance(item, Claim):
                out.append((item, [item]))
            elif isinstance(item, Derivation):
                out.append((item, item.step_claims()))
            else:
                out.append((item, []))
        return out

    def _lookup(self, claim: Claim, cache: ProofCache) -> tuple[str, Result | None]:
        """Return the claim's cache key and its cached result, if the cache may serve it.

        A hit is served only after the numeric evaluator re-confirms it in this
        run (:func:`~litproof.checker.reconfirm`); one that does not, and an entry
        dropped for its metadata, is reported (:meth:`_rejected`) and the claim
        is checked afresh.
        """
        key, hit, why = self._serve(claim, cache)
        self._rejected(claim, why)
        return key, hit

    def _cached(self, claim: Claim, cache: ProofCache) -> tuple[str, Result | None, str | None]:
        """Return the claim's cache key, the entry under it if its metadata match, and why it was dropped if not."""
        meta = cache_meta(self.library, claim, self.samples)
        key = cache_key(self.library, claim, self.samples, meta)
        cache.used.add(key)
        return (key, *cache.lookup(key, meta)) if self.use_cache else (key, None, None)

    def _rejected(self, claim: Claim, why: str | None) -> None:
        """Remember, for the summary and the report, whether this run dropped the cache's entry for ``claim``."""
        self.rejected.pop(claim.id, None)
        if why is not None:
            self.rejected[claim.id] = why
            self.warnings.append(f"{claim.id}: {why}; checked afresh")

    def _serve(self, claim: Claim, cache: ProofCache) -> tuple[str, Result | None, str | None]:
        """Return the claim's key, its cached entry if it may be served, and why it may not, if there was one."""
        key, hit, dropped = self._cached(claim, cache)
        if hit is None:
            return key, None, dropped
        why = reconfirm(self.library, claim, hit, random.Random())
        if why is not None:
            return key, None, f"a cached {hit.verdict.value} did not re-confirm ({why})"
        return key, hit, None

    def _serve_all(self, claims: list[Claim], cache: ProofCache) -> list[tuple[str, Result | None, str | None]]:
        """Look up and re-confirm every claim's entry, on worker processes when there are many.

        Fingerprints and re-confirmation are most of a cached run, and each claim's is independent.
        """
        jobs = self.jobs if self.jobs is not None else min(2, os.cpu_count() or 1)
        if not self.use_cache or jobs <= 1 or len(claims) < 32 or "fork" not in multiprocessing.get_all_start_methods():
            return [self._serve(claim, cache) for claim in claims]
        out: list[tuple[str, Result | None, str | None]] = [("", None, None)] * len(claims)
        batch = (self, claims, cache.directory)
        with multiprocessing.get_context("fork").Pool(jobs, initializer=_hand_over, initargs=(batch,)) as pool:
            for n, served in pool.imap_unordered(_serve_in_worker, range(len(claims)), chunksize=8):
                out[n] = served
        return out

    def _store(self, claim: Claim, key: str, result: Result, cache: ProofCache) -> Result:
        """Keep a decided result (PROVED or REFUTED) in the cache; UNKNOWN is tried again next time.

        A result checked afresh because the cache's entry was dropped says so
        (``cache_rejected``), in this run only: the entry stored does not.
        """
        result.id = claim.id
        result.cache_rejected = None
        if result.verdict in {Verdict.PROVED, Verdict.REFUTED}:
            cache.put(key, result, cache_meta(self.library, claim, self.samples))
        result.cache_rejected = self.rejected.get(claim.id)
        return result

    def check_one(self, claim: Claim, cache: ProofCache | None = None) -> Result:
        """Check one claim (or derivation step), from the cache when unchanged; a step's citations too."""
        cache = cache if cache is not None else ProofCache(self.cache_dir)
        key, hit = self._lookup(claim, cache)
        if hit is not None:
            hit.id = claim.id
            result = hit
        else:
            result = self._store(
                claim, key, check_claim(self.library, claim, timeout=self.timeout, samples=self.samples), cache
            )
        return self._cited(claim, result, lambda id: self.check_item(self.library[id], cache))

    def _cited(self, claim: Claim, result: Result, verdict_of: Callable[[str], Result]) -> Result:
        """Return UNKNOWN for a step that cites anything but a definition or a PROVED claim (:func:`checker.cited`)."""
        return cited(self.library, claim, result, verdict_of)

    def check_item(self, item: Item, cache: ProofCache | None = None) -> Result:
        """Check a claim, or every step of a derivation; a definition is DEFINED."""
        if isinstance(item, Claim):
            return self.check_one(item, cache)
        if isinstance(item, Derivation):
            return aggregate(item, [self.check_one(c, cache) for c in item.step_claims()])
        return Result(id=item.id, verdict=Verdict.DEFINED)

    def run(self, ids: Iterable[str] | None = None, progress: ProgressFn | None = None) -> dict[str, Result]:
        """Check the items (all, or ``ids``); return results by id, steps included.

        Claims the cache cannot serve are checked on ``jobs`` worker processes.
        """
        cache = ProofCache(self.cache_dir)
        units = self.units(ids)
        claims = [claim for _, group in units for claim in group]
        total = len(claims) + sum(1 for _, group in units if not group)
        done = 0
        checked: dict[str, Result] = {}
        todo: list[tuple[Claim, str]] = []
        for claim, (key, hit, why) in zip(claims, self._serve_all(claims, cache), strict=True):
            cache.used.add(key)
            self._rejected(claim, why)
            if hit is not None:
                hit.id = claim.id
                checked[claim.id] = hit
                done += 1
                if progress:
                    progress(done, total, claim.id)
            else:
                todo.append((claim, key))
        for claim, key, result in self._check_all(todo):
            checked[claim.id] = self._store(claim, key, result, cache)
            done += 1
            if progress:
                progress(done, total, claim.id)
        for claim in claims:  # citations: a cited claim outside ``ids`` is checked too, from the cache when it can be
            checked[claim.id] = self._cited(claim, checked[claim.id], lambda id: self._verdict_of(id, checked, cache))
        results: dict[str, Result] = {}
        for item, group in units:
            if not group:
                results[item.id] = Result(id=item.id, verdict=Verdict.DEFINED)
                done += 1
                if progress:
                    progress(done, total, item.id)
            elif isinstance(item, Derivation):
                steps = [checked[c.id] for c in group]
                results.update({r.id: r for r in steps})
                results[item.id] = aggregate(item, steps)
            else:
                results[item.id] = checked[group[0].id]
        if ids is None and self.use_cache:
            cache.prune(engine_digest())
        return results

    def _verdict_of(self, id: str, checked: dict[str, Result], cache: ProofCache) -> Result:
        item = self.library[id]
        if isinstance(item, Derivation):
            steps = [c.id for c in item.step_claims()]
            if all(s in checked for s in steps):
                return aggregate(item, [checked[s] for s in steps])
        elif id in checked:
            return checked[id]
        return self.check_item(item, cache)

    def _check_all(self, todo: list[tuple[Claim, str]]) -> Iterator[tuple[Claim, str, Result]]:
        """Yield ``(claim, key, result)`` for each claim, on worker processes when it pays."""
        jobs = self.jobs if self.jobs is not None else min(2, os.cpu_count() or 1)
        if jobs <= 1 or len(todo) < 4 or "fork" not in multiprocessing.get_all_start_methods():
            for claim, key in todo:
                yield claim, key, check_claim(self.library, claim, timeout=self.timeout, samples=self.samples)
            return
        batch = (self.library, [c for c, _ in todo], self.timeout, self.samples)
        with multiprocessing.get_context("fork").Pool(jobs, initializer=_hand_over, initargs=(batch,)) as pool:
            for n, result in pool.imap_unordered(_check_in_worker, range(len(todo))):
                yield todo[n][0], todo[n][1], result


def _hand_over(batch: tuple) -> None:
    """Pool initializer: keep the batch in the worker's own process object (forked, so nothing is pickled).

    The parent writes no global: what a worker works on lives on that worker's
    :func:`multiprocessing.current_process`, and dies with it.
    """
    multiprocessing.current_process().litproof_batch = batch  # type: ignore[attr-defined]


def _batch() -> tuple:
    """Return the batch :func:`_hand_over` gave this worker."""
    return multiprocessing.current_process().litproof_batch  # type: ignore[attr-defined]


def _serve_in_worker(n: int) -> tuple[int, tuple[str, Result | None, str | None]]:
    """Look up and re-confirm claim ``n`` of the worker's batch."""
    verifier, claims, directory = _batch()
    return n, verifier._serve(claims[n], ProofCache(directory))


def _check_in_worker(n: int) -> tuple[int, Result]:
    """Check claim ``n`` of the worker's batch."""
    library, claims, timeout, samples = _batch()
    return n, check_claim(library, claims[n], timeout=timeout, samples=samples)


def expected_for(library: Library, id: str) -> Verdict:
    """Return the verdict item ``id`` (or derivation step ``id``) must get."""
    owner = library.items.get(id) or library.items[id.split("/step-")[0]]
    return expected_verdict(owner)


def failures(library: Library, results: dict[str, Result]) -> list[Result]:
    """Return the results whose verdict is not the one their item must get."""
    return [r for id, r in results.items() if r.verdict != expected_for(library, id)]


def _entry(library: Library, item: Item, result: Result) -> dict[str, Any]:
    return {
        "id": item.id,
        "name": item.name,
        "label": item.label,
        "chapter": item.chapter,
        "kind": item.kind,
        "verdict": result.verdict.value,
        "expected": expected_verdict(item).value,
        "seconds": round(result.seconds, 4),
        "cached": result.cached,
        "depends_on": library.direct_dependencies(item),
        "as_printed": item.as_printed,
        "corrects": item.corrects,
        "counterexample": result.counterexample,
        "lhs_value": result.lhs_value,
        "rhs_value": result.rhs_value,
        "residual": result.residual,
        "message": result.message,
        "falsifier_points": result.points,
        "source": f"{item.source.relative}:{item.source.line}",
        "cache_rejected": result.cache_rejected,
    }


def write_report(
    library: Library, results: dict[str, Result], path: Path, seconds: float, shown: dict[str, str] | None = None
) -> dict[str, Any]:
    """Write ``build/report.json`` (one entry per item, steps included) and return it."""
    entries = []
    for item in library:
        if item.id not in results:
            continue
        entry = _entry(library, item, results[item.id])
        if shown is not None:
            entry["shown_on"] = shown.get(item.id)
        entries.append(entry)
        if isinstance(item, Derivation):
            for claim in item.step_claims():
                if claim.id in results:
                    step = _entry(library, claim, results[claim.id])
                    step["kind"] = "step"
                    if shown is not None:
                        step["shown_on"] = shown.get(claim.id)
                    entries.append(step)
    counts = Counter(e["verdict"] for e in entries)
    report = {
        "engine_version": engine_digest(),
        "sympy_version": sympy.__version__,
        "generated": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "seconds": round(seconds, 3),
        "counts": dict(sorted(counts.items())),
        "failures": [r.id for r in failures(library, results)],
        "cache_rejected": [
            {"id": id, "reason": r.cache_rejected, "source": source_of(library, id)}
            for id, r in results.items()
            if r.cache_rejected is not None
        ],
        "items": entries,
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomically(path, json.dumps(report, indent=2, ensure_ascii=False) + "\n")
    return report


def summary_table(library: Library, results: dict[str, Result], seconds: float, slowest: int = 5) -> str:
    """Return a plain-text summary: counts per verdict, total time, slowest items."""
    counts = Counter(r.verdict.value for id, r in results.items() if "/step-" not in id)
    steps = Counter(r.verdict.value for id, r in results.items() if "/step-" in id)
    lines = ["verdict     items  steps", "----------  -----  -----"]
    for verdict in Verdict:
        if counts[verdict.value] or steps[verdict.value]:
            lines.append(f"{verdict.value:<10}  {counts[verdict.value]:>5}  {steps[verdict.value]:>5}")
    cached = sum(1 for r in results.values() if r.cached)
    proof_seconds = sum(r.seconds for id, r in results.items() if not isinstance(library.items.get(id), Derivation))
    lines.append(f"total {seconds:.2f} s wall, {proof_seconds:.2f} s in proofs; {cached} results from cache")
    per_chapter: dict[str, float] = {}
    for id, r in results.items():
        owner = library.items.get(id) or library.items.get(id.split("/step-")[0])
        if owner is not None and not isinstance(library.items.get(id), Derivation) and not r.cached:
            per_chapter[owner.chapter] = per_chapter.get(owner.chapter, 0.0) + r.seconds
    if any(v > 0 for v in per_chapter.values()):
        lines.append("proof seconds by chapter: " + ", ".join(f"{ch} {sec:.2f}" for ch, sec in per_chapter.items()))
    # the slowest proofs, by the seconds of the run that decided them (a cached result keeps its own)
    ranked = sorted(
        ((r.seconds, id, r.cached) for id, r in results.items() if not isinstance(library.items.get(id), Derivation)),
        reverse=True,
    )
    if ranked and ranked[0][0] > 0:
        lines.append(
            "slowest: " + ", ".join(f"{id} {s:.2f} s" + (" (cached)" if c else "") for s, id, c in ranked[:slowest])
        )
    lines += _warning_lines(library, results)
    bad = failures(library, results)
    for r in bad:
        detail = r.message or r.residual or ""
        if r.counterexample:
            detail += " counterexample: " + ", ".join(f"{k} = {v}" for k, v in r.counterexample.items())
        lines.append(
            f"FAIL {r.id}: {r.verdict.value} (expected {expected_for(library, r.id).value}) "
            f"{detail.strip()}  {source_of(library, r.id)}"
        )
        item = library.items.get(r.id) or library.steps.get(r.id)
        if item is not None and item.doc:
            lines.append(f"     meaning: {item.doc}")
    return "\n".join(lines)


def _warning_lines(library: Library, results: dict[str, Result]) -> list[str]:
    """Return the summary's warnings: the checker's (unneeded citations), then each cache entry the run dropped."""
    lines = [f"warning: {w} ({source_of(library, r.id)})" for r in results.values() for w in r.warnings]
    lines += [
        f"warning: the proof cache's entry for {id} was dropped: {r.cache_rejected}; checked afresh "
        f"({source_of(library, id)})"
        for id, r in results.items()
        if r.cache_rejected is not None
    ]
    return lines


def source_of(library: Library, id: str) -> str:
    """Return ``file:line`` of an item or of a derivation step, relative when possible, for editors to jump to."""
    item = library.items.get(id) or library.steps.get(id)
    return f"{item.source.relative}:{item.source.line}" if item is not None else "?"
