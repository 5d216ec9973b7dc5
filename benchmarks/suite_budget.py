"""Benchmark the test budget: ``make test`` against a cold ``make verify FRESH=1``, one after the other.

Run with ``.venv/bin/python benchmarks/suite_budget.py [--runs 3]`` on a quiet
machine. Each round times a cold ``make verify FRESH=1`` and then ``make test``
(which then finds the proofs cached, as it does after a verify); medians and
the ratio are printed. Issue 9's budget is a ratio of at most 4. Nothing here
is a test: timings vary with the machine, so no number is asserted.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def timed(cmd: list[str]) -> float:
    """Run ``cmd`` in the repository; return its wall seconds (it must succeed)."""
    start = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, env={**os.environ, "NO_MKDOCS_2_WARNING": "1"})
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--test-runs", type=int, default=1, help="make test runs per round (it takes minutes)")
    args = parser.parse_args()
    verify, test = [], []
    for _ in range(args.runs):
        verify.append(timed(["make", "verify", "FRESH=1"]))
        if len(test) < args.test_runs:
            test.append(timed(["make", "test"]))
    v, t = statistics.median(verify), statistics.median(test)
    print(f"cores: {os.cpu_count()}")
    print(f"make verify FRESH=1 (wall): median {v:7.2f} s  {[round(x, 2) for x in verify]}")
    print(f"make test (wall):           median {t:7.2f} s  {[round(x, 2) for x in test]}")
    print(f"ratio: {t / v:.2f} (budget: at most 4)")


if __name__ == "__main__":
    main()
