"""A CPU-time limit for one check: running out is UNKNOWN, never PROVED."""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator

__all__ = ["CheckTimeout", "time_limit"]


class CheckTimeout(Exception):
    """Raised inside a check when its time limit runs out."""


@contextlib.contextmanager
def time_limit(seconds: float | None) -> Iterator[None]:
    """Raise :class:`CheckTimeout` in the block after ``seconds`` of CPU time (main thread only)."""
    if not seconds or threading.current_thread() is not threading.main_thread():
        yield
        return

    state = {"done": False}

    def handler(signum: int, frame: object) -> None:
        if not state["done"]:
            raise CheckTimeout

    # CPU time of this process, not wall time: a loaded machine must not turn a proof into UNKNOWN
    previous = signal.signal(signal.SIGPROF, handler)
    # keep firing every 50 ms: a signal that lands in a finaliser is swallowed, the next one is not
    signal.setitimer(signal.ITIMER_PROF, seconds, 0.05)
    try:
        yield
    finally:
        state["done"] = True  # first, so that a late signal cannot interrupt the clean-up
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, previous)
