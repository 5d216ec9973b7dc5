"""Benchmark what an edit costs the next `make verify`: warm, after a presentation edit, after an engine edit and its revert.

Run with ``.venv/bin/python benchmarks/edit_costs.py [--runs 3] [--reverts 1]``.
It times, alternately and ``--runs`` times each:

* a warm ``litproof verify`` (what ``make verify`` runs; a private cache, primed by one cold run first);
* the same right after a comment is added to ``src/litproof/printing.py`` and ``src/litproof/render.py``
  (presentation modules: the engine digest must not move, so the run stays warm);

and then, ``--reverts`` times, an edit of an engine module (a comment in ``src/litproof/decide/exact.py``)
followed by a run, the revert, and another run. A run is *cold* when the proof cache served none of its
results. The done-when of issue 20: the presentation edit within 2x the warm run (medians), and an engine
edit and its revert cost one cold run, not two.

Every edited file is restored, whatever happens. The cache lives in a temporary folder, so the tree's own
``build/cache`` is not touched. Nothing here is a test: timings vary with the machine, so no number is
asserted; the script prints medians, the ratio and the cold-run count.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "litproof"
PRESENTATION = (SRC / "printing.py", SRC / "render.py")
ENGINE = SRC / "decide" / "exact.py"


@contextmanager
def commented(paths: tuple[Path, ...], note: str) -> Iterator[None]:
    """Append a comment line to each of ``paths``; restore their exact bytes on leaving."""
    saved = {p: p.read_bytes() for p in paths}
    try:
        for p in paths:
            p.write_bytes(saved[p] + f"# {note}\n".encode())
        yield
    finally:
        for p, data in saved.items():
            p.write_bytes(data)


def verify(cache: Path) -> tuple[float, int, int]:
    """Run ``litproof verify`` on ``cache``; return (wall seconds, results served from the cache, results)."""
    report = cache.parent / "report.json"
    cmd = [sys.executable, "-m", "litproof", "verify", "--quiet", "--cache", str(cache), "--report", str(report)]
    start = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True)
    wall = time.perf_counter() - start
    items = json.loads(report.read_text())["items"]
    return wall, sum(1 for i in items if i.get("cached")), len(items)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=3, help="warm and presentation-edit runs, alternately")
    parser.add_argument("--reverts", type=int, default=1, help="engine edit-and-revert cycles")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "proofs"
        wall, served, total = verify(cache)
        print(f"prime (cold): {wall:.1f} s, {served}/{total} from cache")
        warm, edited = [], []
        for n in range(args.runs):
            wall, served, total = verify(cache)
            warm.append(wall)
            print(f"warm {n + 1}: {wall:.1f} s, {served}/{total} from cache")
            with commented(PRESENTATION, f"benchmark: presentation edit {n + 1}"):
                wall, served, total = verify(cache)
            edited.append(wall)
            print(f"presentation edit {n + 1} (printing.py, render.py): {wall:.1f} s, {served}/{total} from cache")
        cold_runs, cycle_walls = 0, []
        for n in range(args.reverts):
            with commented((ENGINE,), f"benchmark: engine edit {n + 1}"):
                edit = verify(cache)
            revert = verify(cache)
            cold = [run for run in (edit, revert) if run[1] == 0]
            cold_runs += len(cold)
            cycle_walls.append(edit[0] + revert[0])
            print(
                f"engine edit {n + 1} (decide/exact.py): {edit[0]:.1f} s, {edit[1]}/{edit[2]} from cache; "
                f"revert: {revert[0]:.1f} s, {revert[1]}/{revert[2]} from cache; cold runs: {len(cold)}"
            )
    w, e = statistics.median(warm), statistics.median(edited)
    print(f"median warm verify: {w:.1f} s; median after a presentation edit: {e:.1f} s; ratio {e / w:.2f} (<= 2)")
    if args.reverts:
        print(
            f"engine edit and revert: {cold_runs / args.reverts:.1f} cold runs per cycle (1 wanted, not 2); "
            f"median cycle {statistics.median(cycle_walls):.1f} s"
        )


if __name__ == "__main__":
    main()
