"""The pytest plugin: one test item per claim and per derivation step.

Explanation
===========
Every module of the content package (the ini option ``litproof_package``) is
collected as a :class:`ClaimsFile`; each claim and each derivation step in it
becomes a :class:`ClaimItem` named by its id, so ``pytest derivations -k eq-7``
re-runs one proof. An item passes when the verdict is the one the item must
get: PROVED, or REFUTED for a statement kept as printed. A failure is a
:class:`ClaimFailure`, reported as the id, the content file and line, the
residual and the counterexample, without a traceback of the engine.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from .checker import Result, expected_verdict
from .library import Library
from .model import Claim, Derivation, Item, LibraryError
from .settings import Settings
from .verify import Verifier

__all__ = ["ClaimFailure", "ClaimItem", "ClaimsFile"]

_KEY = pytest.StashKey[dict]()


def pytest_addoption(parser: pytest.Parser) -> None:
    """Declare the ini option and the command-line switch."""
    parser.addini("litproof_package", "the content package whose claims become test items", default="")
    group = parser.getgroup("litproof")
    group.addoption("--litproof-fresh", action="store_true", help="ignore the proof cache")


def _state(config: pytest.Config) -> dict:
    if _KEY not in config.stash:
        package = config.getini("litproof_package")
        root = Path(str(config.rootpath))
        state: dict = {"package": package, "dir": None, "library": None, "verifier": None}
        if package:
            state["dir"] = (root / package.replace(".", os.sep)).resolve()
        config.stash[_KEY] = state
    return config.stash[_KEY]


def _library(config: pytest.Config) -> tuple[Library, Verifier]:
    state = _state(config)
    if state["library"] is None:
        fresh = config.getoption("--litproof-fresh") or None
        try:
            settings = Settings.load(Path(str(config.rootpath)), package=state["package"], fresh=fresh)
            library = settings.library()
        except LibraryError as exc:
            raise pytest.UsageError(f"litproof: the content breaks the library's rules:\n{exc}") from None
        state["library"], state["verifier"] = library, settings.verifier(library)
    return state["library"], state["verifier"]


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> ClaimsFile | None:
    """Collect each content module as a file of claims."""
    state = _state(parent.config)
    if state["dir"] is None or file_path.suffix != ".py" or file_path.name == "__init__.py":
        return None
    if state["dir"] not in file_path.resolve().parents:
        return None
    return ClaimsFile.from_parent(parent, path=file_path)


class ClaimFailure(AssertionError):
    """A claim whose verdict is not the one it must get."""

    def __init__(self, item: Item, claim_id: str, result: Result, expected: str, claim: Claim | None = None) -> None:
        self.item, self.claim_id, self.result, self.expected, self.claim = item, claim_id, result, expected, claim
        super().__init__(self.describe())

    def describe(self) -> str:
        """Return the located, short failure message."""
        r = self.result
        source = self.claim.source if self.claim is not None else self.item.source
        lines = [
            f"claim {self.claim_id} ({self.item.name}) is {r.verdict.value}, expected {self.expected}",
            f"  defined at {source.relative}:{source.line}",
        ]
        doc = (self.claim.doc if self.claim is not None else None) or self.item.doc
        if doc:
            lines.insert(1, f"  meaning: {doc}")
        if r.residual:
            lines.append(f"  residual: {r.residual}")
        if r.counterexample is not None:
            point = ", ".join(f"{k} = {v}" for k, v in r.counterexample.items()) or "(no free symbols)"
            lines.append(f"  counterexample: {point}")
            lines.append(f"  lhs there: {r.lhs_value}")
            lines.append(f"  rhs there: {r.rhs_value}")
        if r.message:
            lines.append(f"  {r.message}")
        for warning in r.warnings:
            lines.append(f"  warning: {warning}")
        return "\n".join(lines)


class ClaimsFile(pytest.File):
    """A content module: its claims and derivation steps."""

    def collect(self) -> Iterator[ClaimItem]:
        """Yield one item per claim, per as-printed derivation, and per derivation step."""
        library, _ = _library(self.config)
        here = self.path.resolve()
        for item in library:
            if Path(item.source.file).resolve() != here:
                continue
            if isinstance(item, Claim):
                yield ClaimItem.from_parent(self, name=item.id, owner=item, claim=item)
            elif isinstance(item, Derivation) and item.as_printed:
                yield ClaimItem.from_parent(self, name=item.id, owner=item, claim=None)
            elif isinstance(item, Derivation):
                for step in item.step_claims():
                    yield ClaimItem.from_parent(self, name=step.id, owner=item, claim=step)


class ClaimItem(pytest.Item):
    """One claim, or one derivation step, checked by the engine."""

    def __init__(self, *, owner: Item, claim: Claim | None, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.owner, self.claim = owner, claim

    def runtest(self) -> None:
        """Check the claim (served from the proof cache when unchanged)."""
        _, verifier = _library(self.config)
        result = verifier.check_one(self.claim) if self.claim is not None else verifier.check_item(self.owner)
        expected = expected_verdict(self.owner)
        if result.verdict != expected:
            raise ClaimFailure(self.owner, self.name, result, expected.value, self.claim)

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException], style: Any = None) -> str | Any:
        """Print the located message, not the engine's traceback."""
        if isinstance(excinfo.value, ClaimFailure):
            return excinfo.value.describe()
        return super().repr_failure(excinfo, style=style)

    def reportinfo(self) -> tuple[str, int, str]:
        """Point at the content file and line, not at this plugin."""
        source = self.claim.source if self.claim is not None else self.owner.source
        return source.file, source.line - 1, f"claim {self.name}"
