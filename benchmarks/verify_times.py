"""Benchmark the checker: cold and cached `litproof verify`, per chapter, and `mkdocs build`.

Run with ``.venv/bin/python benchmarks/verify_times.py [--runs 3]``. Each cold
run uses a fresh cache directory; medians are reported. Nothing here is a test:
timings vary with the machine, so no number is asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


#: CPU seconds (user, of the command and every child it waited for), one list per timed command line.
CPU: dict[str, list[float]] = defaultdict(list)


def timed(cmd: list[str], env: dict[str, str] | None = None, what: str = "") -> float:
    """Run ``cmd``; return its wall seconds and record its user CPU seconds under ``what``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    start = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, env={**os.environ, **(env or {})})
    wall = time.perf_counter() - start
    CPU[what].append(resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before)
    return wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--chapter", nargs="*", default=["appendix-a"], help="chapters to also time on their own, cold")
    parser.add_argument("--no-site", action="store_true", help="do not time the site build")
    args = parser.parse_args()
    py = sys.executable
    cold, cached, per_chapter, site = [], [], defaultdict(list), []
    alone: dict[str, list[float]] = defaultdict(list)  # one chapter checked on its own, cold: wall seconds
    for _ in range(args.runs):
        with tempfile.TemporaryDirectory() as tmp:
            cache, report = Path(tmp) / "cache", Path(tmp) / "report.json"
            verify = [py, "-m", "litproof", "verify", "--quiet", "--cache", str(cache), "--report", str(report)]
            cold.append(timed(verify, what="cold"))
            data = json.loads(report.read_text())
            sums = defaultdict(float)
            for entry in data["items"]:
                if entry["kind"] != "derivation":
                    sums[entry["chapter"]] += entry["seconds"]
            for chapter, seconds in sums.items():
                per_chapter[chapter].append(seconds)
            cached.append(timed(verify, what="cached"))
        for chapter in args.chapter:
            with tempfile.TemporaryDirectory() as tmp:
                alone[chapter].append(
                    timed(
                        [
                            py,
                            "-m",
                            "litproof",
                            "verify",
                            "--quiet",
                            "--chapter",
                            chapter,
                            "--cache",
                            str(Path(tmp) / "cache"),
                        ]
                    )
                )
        if args.no_site:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            site.append(
                timed([py, "-m", "mkdocs", "build", "--strict", "--site-dir", tmp], {"NO_MKDOCS_2_WARNING": "1"})
            )
    print(f"runs: {args.runs}, cores: {os.cpu_count()}")
    print(f"make verify, cold (wall):   median {statistics.median(cold):6.2f} s  {[round(x, 2) for x in cold]}")
    print(f"make verify, cached (wall): median {statistics.median(cached):6.2f} s  {[round(x, 2) for x in cached]}")
    for what, values in CPU.items():
        if what:
            print(
                f"make verify, {what} (user CPU): median {statistics.median(values):6.2f} s  {[round(x, 2) for x in values]}"
            )
    if site:
        print(f"make site (cached proofs):  median {statistics.median(site):6.2f} s  {[round(x, 2) for x in site]}")
    print("proof seconds per chapter (sum over claims, cold, median):")
    for chapter, values in per_chapter.items():
        print(f"  {chapter:<15} {statistics.median(values):6.2f} s")
    for chapter, values in alone.items():
        print(
            f"{chapter} alone, cold (wall, incl. start-up): median {statistics.median(values):6.2f} s  {[round(x, 2) for x in values]}"
        )


if __name__ == "__main__":
    main()
