r"""Which atoms of a formula are relations, as MathJax's TeX input decides it.

Explanation
-----------
The docs rule (:func:`litproof.render.check_prose`) lets inline math name
symbols, never state a relation. What counts as a relation is TeX's own class
REL, and it is not a list kept here: :class:`TexClasses` asks MathJax (``node
texclass.cjs``, MathJax's TeX parser with every package it loads and its
operator dictionary) to parse each fragment and report the nodes whose class is
REL: ``\le``, ``\triangleq``, ``\to``, ``\mathrel{x}``, ``\char"3D``, a macro
defined in the fragment, a character of the operator dictionary such as ``⩽``.
It also says which single characters are relations as math, for the words
around the fragments.

Answers are kept in a JSON file keyed by the script and MathJax's version, but
an answer read from it is never used unconfirmed: each process asks MathJax
again, once, for every fragment and character it needs (about 1 s for every
fragment of the notes), and a cached answer MathJax contradicts is recorded in
:attr:`TexClasses.rejected` (the plugin reports it). A forged entry ("``=`` is
no relation") can therefore not hide a relation from the docs rule.

Examples
--------
>>> classes = default_classes()  # doctest: +SKIP
>>> classes.relations([r"a \le b", r"\mathbf{K}_f"])  # doctest: +SKIP
[[('\\le', '≤')], []]
"""

from __future__ import annotations

import atexit
import functools
import hashlib
import json
import shutil
import subprocess
from collections.abc import Iterable
from pathlib import Path
from typing import IO, Any

from ._files import read_cache, write_atomically

__all__ = ["TexClassError", "TexClasses", "default_classes"]

SCRIPT = Path(__file__).with_name("texclass.cjs")
#: where the repository keeps MathJax and its caches (the package is installed from its src/ folder)
_ROOT = Path(__file__).resolve().parents[2]


class TexClassError(Exception):
    """A fragment MathJax could not parse."""

    def __init__(self, tex: str, message: str) -> None:
        super().__init__(f"MathJax cannot parse {tex!r}: {message}")
        self.tex, self.message = tex, message


class TexClasses:
    """A MathJax process, started when first needed, that reports the relations in TeX fragments."""

    def __init__(self, node_modules: Path, cache: Path | None = None, node: str | None = None) -> None:
        self.node_modules = Path(node_modules)
        self.cache = Path(cache) if cache else None
        self.node = node or shutil.which("node") or "node"
        self.process: subprocess.Popen[str] | None = None
        self.started = 0
        self._fragments: dict[str, Any] = {}
        self._chars: dict[str, bool] = {}
        self._dirty = False
        #: what this process has asked MathJax itself; an answer read from the cache is re-asked before it is used
        self._confirmed: set[str] = set()
        self._confirmed_chars: set[str] = set()
        #: the cached answers MathJax contradicted in this process: (what, the cache's answer, MathJax's)
        self.rejected: list[tuple[str, Any, Any]] = []
        self._load()

    def _engine(self) -> str:
        package = self.node_modules / "mathjax" / "package.json"
        version = json.loads(package.read_text(encoding="utf-8")).get("version", "") if package.exists() else ""
        return hashlib.sha256(json.dumps([SCRIPT.read_text(encoding="utf-8"), version]).encode()).hexdigest()

    def _load(self) -> None:
        data = read_cache(self.cache, self._engine())
        self._fragments = data.get("fragments", {})
        self._chars = data.get("chars", {})

    def save(self) -> None:
        """Write what MathJax said to the cache, if it said anything new."""
        if self.cache is None or not self._dirty:
            return
        data = {"engine": self._engine(), "fragments": self._fragments, "chars": self._chars}
        write_atomically(self.cache, json.dumps(data, sort_keys=True, ensure_ascii=False))
        self._dirty = False

    def _pipes(self) -> tuple[IO[str], IO[str]]:
        if self.process is None or self.process.poll() is not None:
            if not (self.node_modules / "mathjax").is_dir():
                raise FileNotFoundError(f"MathJax is not installed under {self.node_modules}; run `npm ci`")
            self.process = subprocess.Popen(
                [self.node, str(SCRIPT), str(self.node_modules)],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                text=True,
                encoding="utf-8",
            )
            self.started += 1
            assert self.process.stdout is not None, "started with its output piped"
            if not json.loads(self.process.stdout.readline() or "{}").get("ready"):
                raise RuntimeError("the MathJax process (texclass.cjs) did not start")
        assert self.process.stdin is not None and self.process.stdout is not None, "started with both piped"
        return self.process.stdin, self.process.stdout

    def _ask(self, requests: list[dict[str, str]]) -> list[dict[str, Any]]:
        stdin, stdout = self._pipes()
        for n, request in enumerate(requests):
            stdin.write(json.dumps({"id": n, **request}) + "\n")
        stdin.flush()
        replies = [json.loads(stdout.readline()) for _ in requests]
        if [r.get("id") for r in replies] != list(range(len(requests))):
            raise RuntimeError("the MathJax process (texclass.cjs) replied out of order")
        self._dirty = True
        return replies

    def relations(self, fragments: Iterable[str]) -> list[list[tuple[str, str]]]:
        r"""Return, for each TeX fragment, its relations as ``(tex, text)``; raise :class:`TexClassError` if one fails.

        ``tex`` is the TeX that made the relation (``\le``; empty for a character of
        a ``\text``), ``text`` the character it sets (empty for ``\mathrel{x}``).
        """
        fragments = list(fragments)
        todo = [f for f in dict.fromkeys(fragments) if f not in self._confirmed]
        if todo:
            for tex, reply in zip(todo, self._ask([{"tex": f} for f in todo]), strict=True):
                answer = (
                    {"error": reply["error"]} if "error" in reply else {"rel": reply["rel"], "words": reply["words"]}
                )
                cached = self._fragments.get(tex)
                if cached is not None and cached != answer:
                    self.rejected.append((tex, cached, answer))
                self._fragments[tex] = answer
                self._confirmed.add(tex)
            self.save()
        out = []
        for tex in fragments:
            known = self._fragments[tex]
            if "error" in known:
                raise TexClassError(tex, known["error"])
            out.append([(a, b) for a, b in known["rel"]])
        return out

    def words(self, fragments: Iterable[str]) -> list[list[tuple[str, str]]]:
        r"""Return, for each TeX fragment, the words it sets as text, as ``(tex, text)``: ``(r"\text{ is }", " is ")``.

        A text node (``\text``, ``\mbox``, ``\textrm``, ...: MathJax's ``mtext``) is
        reported when it holds a letter. Call :meth:`relations` on the same fragments first.
        """
        fragments = list(fragments)
        self.relations(fragments)
        return [[(a, b) for a, b in self._fragments[tex]["words"]] for tex in fragments]

    def relation_chars(self, text: str) -> set[str]:
        """Return the characters of ``text`` that MathJax sets as a relation when each stands alone as math."""
        todo = "".join(c for c in dict.fromkeys(text) if c not in self._confirmed_chars)
        if todo:
            rel = self._ask([{"chars": todo}])[0]["rel"]
            for c in todo:
                if c in self._chars and self._chars[c] != (c in rel):
                    self.rejected.append((c, self._chars[c], c in rel))
                self._chars[c] = c in rel
            self._confirmed_chars.update(todo)
            self.save()
        return {c for c in text if self._chars[c]}

    def close(self) -> None:
        """Stop the node process and write the cache."""
        if self.process is not None:
            if self.process.poll() is None and self.process.stdin is not None:
                self.process.stdin.close()
                self.process.wait(timeout=10)
            if self.process.stdout is not None:
                self.process.stdout.close()
            self.process = None
        self.save()


@functools.cache
def default_classes(node_modules: Path = _ROOT / "node_modules", cache: Path | None = None) -> TexClasses:
    """Return one shared :class:`TexClasses` for these paths (by default the repository's, cached in build/cache)."""
    classes = TexClasses(node_modules, cache or node_modules.parent / "build" / "cache" / "texclass.json")
    atexit.register(classes.close)
    return classes
