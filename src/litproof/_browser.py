"""Which Chromium to drive: the one place that chooses it, for the PDF and for the browser tests."""

from __future__ import annotations

import os
import shutil

__all__ = ["BROWSERS", "chromium"]

#: Tried in this order when ``LITPROOF_CHROMIUM`` is not set. Debian's ``chromium-headless-shell`` is
#: Chromium's own build for driving it without a screen (Blink, V8 and Skia of the same release as
#: ``chromium``), the one Playwright itself runs headless tests in. It starts no browser interface, so
#: it does the same layout, printing and scripting with about a fifth less CPU; ``chromium`` serves too.
BROWSERS = ("chromium-headless-shell", "chromium")


def chromium() -> str:
    """Return the path of the Chromium to drive: ``$LITPROOF_CHROMIUM``, else the first of :data:`BROWSERS` on PATH.

    When neither is installed, return ``/usr/bin/chromium``, so that the error names the usual place.
    """
    chosen = os.environ.get("LITPROOF_CHROMIUM")
    if chosen:
        return chosen
    for name in BROWSERS:
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium"
