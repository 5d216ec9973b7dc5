"""One place for the settings every front end shares: the CLI, the MkDocs plugin, the pytest plugin.

Explanation
===========
:class:`Settings` holds the project root, the content package, the cache
directory (proof results under ``proofs/``, drawn figures under ``figures/``),
the fresh switch and the time limit. :meth:`Settings.load` reads them from the
``litproof`` entry of ``mkdocs.yml`` when there is one, so that every front end
uses the cache the site uses; the environment variable ``LITPROOF_FRESH=1``
turns the fresh switch on everywhere. :meth:`Settings.library` puts the root
on ``sys.path`` (once) and imports the content.

Examples
--------
>>> from pathlib import Path
>>> s = Settings(root=Path("/book"), cache_dir=Path("/book/build/cache"))
>>> str(s.proofs), str(s.figures)
('/book/build/cache/proofs', '/book/build/cache/figures')
"""

from __future__ import annotations

import os
import re
import sys
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import yaml

from .checker import MIN_SAMPLES
from .library import Library
from .model import LibraryError, Source
from .verify import DEFAULT_CACHE_DIR, Verifier

__all__ = ["FRESH_VARIABLE", "Settings", "SettingsError"]

#: The environment variable that turns the fresh switch on for every front end.
FRESH_VARIABLE = "LITPROOF_FRESH"


class SettingsError(LibraryError):
    """A setting no check can run under (zero samples, a negative time limit). The message is one located line."""


def _option_line(config_file: Path, option: str) -> int:
    """Return the line of ``option:`` in ``config_file`` (0 when it is not there)."""
    try:
        text = config_file.read_text(encoding="utf-8")
    except OSError:
        return 0
    m = re.search(rf"^\s*{re.escape(option)}\s*:", text, re.MULTILINE)
    return text.count("\n", 0, m.start()) + 1 if m else 0


class _TolerantLoader(yaml.SafeLoader):
    """A safe loader that reads MkDocs' ``!!python/name:`` and ``!ENV`` tags as None (only our own entry matters)."""


_TolerantLoader.add_multi_constructor("", lambda loader, suffix, node: None)


def site_options(config_file: Path) -> dict[str, Any]:
    """Return the top-level options of ``config_file`` (mkdocs.yml), or {}; tags MkDocs resolves read as None."""
    if not config_file.is_file():
        return {}
    try:
        data = yaml.load(config_file.read_text(encoding="utf-8"), Loader=_TolerantLoader) or {}
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 0
        raise SettingsError(f"{Source(str(config_file), 0).relative}:{line}: cannot read it: {exc}") from None
    return data if isinstance(data, dict) else {}


def plugin_options(config_file: Path) -> dict[str, Any]:
    """Return the options of the ``litproof`` plugin in ``config_file``, or {}."""
    data = site_options(config_file)
    for entry in data.get("plugins") or []:
        if isinstance(entry, dict) and isinstance(entry.get("litproof"), dict):
            return dict(entry["litproof"])
    return {}


@dataclass(frozen=True, kw_only=True)
class Settings:
    """What the CLI, the MkDocs plugin and the pytest plugin must agree on.

    Parameters
    ----------
    root : the project root: ``mkdocs.yml`` lives here, the content package is imported from here.
    package : the content package.
    cache_dir : the cache directory; proofs and figures are kept below it.
    proof_cache : the proof cache, when it is not ``cache_dir / "proofs"`` (the CLI's ``--cache``).
    fresh : ignore the proof cache.
    timeout : the CPU-time limit per claim, in seconds.
    samples : the numeric points every PROVED claim is confirmed at (at least :data:`~litproof.checker.MIN_SAMPLES`).
    """

    root: Path
    package: str = "derivations"
    cache_dir: Path
    proof_cache: Path | None = None
    fresh: bool = False
    timeout: float = 20.0
    samples: int = 24

    def problems(self) -> list[tuple[str, str]]:
        """Return ``(field, why)`` for each setting no check can run under."""
        out = []
        if not isinstance(self.samples, int) or isinstance(self.samples, bool) or self.samples < MIN_SAMPLES:
            out.append(
                (
                    "samples",
                    f"samples is {self.samples!r}: every PROVED claim must be confirmed at {MIN_SAMPLES} "
                    f"numeric points at least; set samples: {MIN_SAMPLES} or more (the default is 24)",
                )
            )
        if not isinstance(self.timeout, (int, float)) or isinstance(self.timeout, bool) or not self.timeout > 0:
            out.append(
                ("timeout", f"timeout is {self.timeout!r}: the time limit per claim is a positive number of seconds")
            )
        if not isinstance(self.package, str) or not re.fullmatch(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*", self.package):
            out.append(("package", f"package is {self.package!r}: the content package is a dotted module name"))
        return out

    @classmethod
    def load(cls, root: Path, *, config_file: Path | None = None, **overrides: Any) -> Settings:
        """Read the settings of the project at ``root``: ``mkdocs.yml``, then the environment, then ``overrides``.

        An override of None is no override.
        """
        root = Path(root).resolve()
        config = config_file or root / "mkdocs.yml"
        options = plugin_options(config)
        settings = cls(
            root=root,
            package=str(options.get("package", "derivations")),
            cache_dir=root / str(options.get("cache_dir", DEFAULT_CACHE_DIR)),
            fresh=bool(options.get("fresh", False)),
            **{k: options[k] for k in ("samples", "timeout") if k in options},
        )
        given = {k: v for k, v in overrides.items() if v is not None}
        settings = replace(settings, **given)
        if os.environ.get(FRESH_VARIABLE) == "1":
            settings = replace(settings, fresh=True)
        for name, why in settings.problems():
            where = (
                "the command line"
                if name in given
                else f"{Source(str(config), 0).relative}:{_option_line(config, name)}"
            )
            raise SettingsError(f"{where}: {why}")
        return settings

    @property
    def proofs(self) -> Path:
        """The proof cache directory."""
        return self.proof_cache if self.proof_cache is not None else self.cache_dir / "proofs"

    @property
    def figures(self) -> Path:
        """Where drawn figures are cached, next to the proofs."""
        return self.cache_dir / "figures"

    @property
    def pdf_pages(self) -> Path:
        """Where the PDF edition remembers the page of every link target between prints."""
        return self.cache_dir / "pdf" / "pages.json"

    def put_root_on_path(self) -> None:
        """Make the content package importable from the root (once, however often it is called)."""
        entry = str(self.root)
        if entry not in sys.path:
            sys.path.insert(0, entry)

    def library(self) -> Library:
        """Import the content package and gather its chapters (raises LibraryError on a broken rule)."""
        self.put_root_on_path()
        return Library.from_package(self.package)

    def verifier(self, library: Library) -> Verifier:
        """Return a :class:`~litproof.verify.Verifier` with this cache, fresh switch and time limit."""
        return Verifier(
            library, cache_dir=self.proofs, use_cache=not self.fresh, timeout=self.timeout, samples=self.samples
        )
