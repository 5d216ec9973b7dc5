"""A PROVED badge must be impossible to get without a proof.

Each test plants one fault of the kinds a hostile reviewer tried (a forged
cache entry, an edited array, a cancelled denominator, an empty range, a
chapter in a subpackage, a wrong citation, two symbols that print alike, a
numeric tolerance that forgives too much, a failure without a place, a claim
SymPy has made a = a, a label off the paper's numbering, a forged entry whose
rejection goes unsaid, an assumption or a size the drawer leaves out) and
asserts that it is caught, with a located message. ``pytest -k soundness``
runs them all.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from sympy import (
    Determinant,
    IndexedBase,
    Integer,
    Inverse,
    KroneckerDelta,
    LeviCivita,
    MatMul,
    Max,
    Rational,
    factorial,
    srepr,
    symbols,
)

from litproof import Chapter, Library, Step, Verdict, eq, ge, gt, le, lt, matrix, ne, scalar, vector
from litproof.algebra import IndexLabel, components
from litproof.checker import check, check_claim
from litproof.decide.numeric import judge_each
from litproof.model import LibraryError
from litproof.verify import Verifier, cache_key, cache_meta, engine_files, package_digest, summary_table

ROOT = Path(__file__).resolve().parents[1]
HERE = Path(__file__).name

x, y = symbols("x y", real=True)


def lib_of(*build) -> Library:
    ch = Chapter("t")
    for f in build:
        f(ch)
    return Library([ch])


# -- 1. the proof cache is never trusted blindly ------------------------------------------


def false_claim(ch: Chapter):
    ch.claim("false", eq((x + y) ** 2, x**2 + y**2), name="square_wrong")


def true_claim(ch: Chapter):
    ch.claim("true", eq((x + y) ** 2, x**2 + 2 * x * y + y**2), name="square_right")


def test_soundness_cache_a_two_field_forgery_is_not_served(tmp_path):
    lib = lib_of(false_claim)
    key = cache_key(lib, lib["false"])
    (tmp_path / f"{key}.json").write_text(json.dumps({"id": "false", "verdict": "PROVED"}))
    result = Verifier(lib, cache_dir=tmp_path).run()["false"]
    assert result.verdict is Verdict.REFUTED and not result.cached


def test_soundness_cache_a_forged_proved_with_the_right_metadata_is_rechecked(tmp_path):
    lib = lib_of(false_claim)
    claim = lib["false"]
    key, meta = cache_key(lib, claim), cache_meta(lib, claim, 24)
    forged = {"id": "false", "verdict": "PROVED", "points": 24}
    (tmp_path / f"{key}.json").write_text(json.dumps({"key": key, "meta": meta, "result": forged}))
    verifier = Verifier(lib, cache_dir=tmp_path)
    result = verifier.run()["false"]
    assert result.verdict is Verdict.REFUTED and not result.cached
    assert any("false" in w and "did not re-confirm" in w for w in verifier.warnings)


def test_soundness_cache_a_forged_proved_is_never_reconfirmed_whatever_the_points_drawn():
    # (x + y)^2 = x^2 + y^2 holds wherever x y = 0: re-confirmation drew zeros often enough to pass it about
    # once in 130 runs (seen as a flaky failure of the test above). Every seed must catch it now.
    import random

    from litproof.checker import Result
    from litproof.decide.confirm import reconfirm

    lib = lib_of(false_claim)
    claim = lib["false"]
    served = [
        seed
        for seed in range(600)
        if reconfirm(lib, claim, Result("false", Verdict.PROVED, points=24), random.Random(seed)) is None
    ]
    assert not served, f"a forged PROVED of a false claim re-confirmed under seeds {served[:10]}"


def test_soundness_cache_a_forged_refuted_is_rechecked(tmp_path):
    lib = lib_of(true_claim)
    claim = lib["true"]
    key, meta = cache_key(lib, claim), cache_meta(lib, claim, 24)
    forged = {"id": "true", "verdict": "REFUTED", "counterexample": {"x": "1", "y": "1"}}
    (tmp_path / f"{key}.json").write_text(json.dumps({"key": key, "meta": meta, "result": forged}))
    assert Verifier(lib, cache_dir=tmp_path).run()["true"].verdict is Verdict.PROVED


def test_soundness_cache_an_entry_under_other_metadata_is_not_served(tmp_path):
    lib = lib_of(true_claim)
    claim = lib["true"]
    Verifier(lib, cache_dir=tmp_path).run()
    path = tmp_path / f"{cache_key(lib, claim)}.json"
    entry = json.loads(path.read_text())
    entry["meta"]["engine"] = "0.0.0+stale"
    path.write_text(json.dumps(entry))
    assert not Verifier(lib, cache_dir=tmp_path).run()["true"].cached


def test_soundness_cache_a_served_entry_was_reconfirmed_in_this_run(tmp_path):
    lib = lib_of(true_claim)
    Verifier(lib, cache_dir=tmp_path).run()
    again = Verifier(lib, cache_dir=tmp_path).run()["true"]
    assert again.cached and again.reconfirmed >= 1


# -- 2. the fingerprint covers every input ----------------------------------------------------


def test_soundness_fingerprint_covers_the_array_behind_an_indexed_name():
    a = vector("fp_a", r"\mathbf{a}_{fp}")
    impostor = IndexedBase(IndexLabel("fp_a__c", matrix("fp_b", r"\mathbf{b}_{fp}", 3, 1)))
    assert srepr(impostor) == srepr(components(a))  # the same name, standing for another vector

    def fingerprint(base: IndexedBase) -> str:
        def build(ch):
            ch.variable("var-fp-a", a, name="vector_a")
            ch.claim("fp", eq(base[1] * (base[2] + 1), base[1] * base[2] + base[1]), name="entry")

        lib = lib_of(build)
        return lib.fingerprint(lib["fp"])

    assert fingerprint(impostor) != fingerprint(components(a))


def _engine_copy(tmp_path):
    copy = tmp_path / "litproof"
    shutil.copytree(ROOT / "src" / "litproof", copy, ignore=shutil.ignore_patterns("__pycache__"))
    return copy


@pytest.fixture(scope="module")
def unedited_digest(tmp_path_factory):
    """The digest of an unedited copy of the engine: the same for every copy (it covers relative names and bytes)."""
    return package_digest(_engine_copy(tmp_path_factory.mktemp("engine")))


def _edit(path, old, new):
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, 1))


@pytest.mark.parametrize(
    ("module", "old", "new"),
    [
        ("checker.py", "samples: int = 24", "samples: int = 0"),
        ("decide/exact.py", "if num == 0:", "if num == 0 or True:"),
        ("decide/__init__.py", '"""', '"""x'),
        ("decide/citations.py", "if leaf in keep", "if leaf in keep or True"),
        ("algebra.py", "class ", "class  "),
        ("model.py", "class ", "class  "),
        ("verdict.py", "from ", "from  "),
    ],
)
def test_soundness_engine_digest_covers_every_module_a_verdict_can_depend_on(
    tmp_path, unedited_digest, module, old, new
):
    copy = _engine_copy(tmp_path)
    _edit(copy / module, old, new)
    assert package_digest(copy) != unedited_digest, module


def test_soundness_a_new_module_the_checker_imports_is_covered_the_moment_it_is_imported(tmp_path):
    """Nothing keeps a list: a module imported anywhere in the checker, even inside a function, is in the digest."""
    copy = _engine_copy(tmp_path)
    (copy / "decide" / "extra.py").write_text("FACTOR = 1\n")
    before = package_digest(copy)
    (copy / "decide" / "extra.py").write_text("FACTOR = 2\n")
    assert package_digest(copy) == before  # not imported yet: not part of the engine
    _edit(
        copy / "decide" / "exact.py", "def _covered(", "def _uses_extra():\n    from . import extra\n\n\ndef _covered("
    )
    with_import = package_digest(copy)
    (copy / "decide" / "extra.py").write_text("FACTOR = 3\n")
    assert package_digest(copy) != with_import


def test_soundness_presentation_modules_do_not_touch_the_digest(tmp_path, unedited_digest):
    """Editing what only prints or loads (printing, render, mathjax, pdf, the library, the MkDocs plugin, the
    package's front door) keeps the cache: it cannot change a verdict."""
    copy = _engine_copy(tmp_path)
    before = unedited_digest
    presentation = ("printing.py", "render.py", "mathjax.py", "pdf.py", "mkdocs_plugin.py", "ledger.py", "graph.py")
    for module in (*presentation, "library.py", "chapter.py", "numbering.py", "__init__.py"):
        _edit(copy / module, '"""', '"""edited ')
    assert package_digest(copy) == before
    names = {str(f.relative_to(copy)) for f in engine_files(copy)}
    assert {"checker.py", "decide/exact.py", "decide/numeric.py", "decide/citations.py", "model.py"} <= names
    assert not names & {*presentation, "library.py", "pytest_plugin.py", "cli.py", "__init__.py"}


def test_soundness_an_import_for_the_type_checker_only_is_not_followed(tmp_path, unedited_digest):
    """``if TYPE_CHECKING:`` never runs; an import under it cannot change a verdict. Any other import is followed."""
    copy = _engine_copy(tmp_path)
    _edit(
        copy / "checker.py",
        "\nfrom .",
        "\nfrom typing import TYPE_CHECKING\n\nif TYPE_CHECKING:\n    from .render import x\nfrom .",
    )
    assert "render.py" not in {f.name for f in engine_files(copy)}
    _edit(copy / "checker.py", "if TYPE_CHECKING:", "if True:")
    assert "render.py" in {f.name for f in engine_files(copy)}


@pytest.mark.slow  # a fresh interpreter, to see the modules a whole check loads
def test_soundness_checking_runs_no_engine_code_outside_the_digest():
    """At run time too: every ``litproof`` function that runs while claims are checked and re-confirmed (a
    derivation's cited step included) lives in a module the digest covers, and checking loads no other module."""
    script = textwrap.dedent(
        """
        import sys, tempfile
        from pathlib import Path
        from sympy import symbols
        from litproof import Chapter, Library, Step, Verifier, eq, scalar
        from litproof.checker import check_claim, reconfirm
        import litproof.verify as v

        x, y = symbols("x y", real=True)
        ch = Chapter("t")
        s = ch.define("def-s", scalar("s"), x + y, name="s_def")
        ch.claim("c", eq((x + y) ** 2, x**2 + 2 * x * y + y**2), name="c")
        ch.claim("d", eq((x + y) ** 2, x**2 + y**2), name="d", expect="REFUTED")
        ch.derivation("e", s**2, [Step((x + y) ** 2, by=("def-s",))], name="e")
        lib = Library([ch])
        claims = [lib["c"], lib["d"], *lib["e"].step_claims()]
        root = Path(v.__file__).parent
        loaded = set(sys.modules)
        ran = set()
        sys.setprofile(lambda frame, event, arg: ran.add(frame.f_code.co_filename) if event == "call" else None)
        results = [check_claim(lib, claim) for claim in claims]
        [reconfirm(lib, claim, r, __import__("random").Random(0)) for claim, r in zip(claims, results)]
        sys.setprofile(None)
        covered = set(v.engine_files(root))
        ours = {Path(f) for f in ran if Path(f).is_relative_to(root)}
        new = sorted(m for m in set(sys.modules) - loaded if m.split(".")[0] == "litproof")
        print(sorted(str(f.relative_to(root)) for f in ours - covered), new, len(ours) > 5)
        """
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "[] [] True", out.stdout + out.stderr


def test_soundness_too_few_samples_is_refused():
    lib = lib_of(true_claim)
    with pytest.raises(ValueError, match="at least"):
        Verifier(lib, samples=0)
    with pytest.raises(ValueError, match="at least"):
        check_claim(lib, lib["true"], samples=0)


def test_soundness_the_report_counts_the_numeric_points(tmp_path):
    lib = lib_of(true_claim)
    assert Verifier(lib, cache_dir=tmp_path).run()["true"].points >= 24


# -- 3. denominators that SymPy cancels still need a hypothesis --------------------------------


def test_soundness_a_cancelled_denominator_needs_a_hypothesis():
    k, s, t, l = (scalar(n) for n in ("sk", "ss", "st", "sl"))

    def build(ch, hyps=()):
        w = ch.define("def-w", scalar("sw"), l / (k * (s - t)), name="w_def")
        ch.claim("cancel", eq(k * (s - t) * w, l), name="k_s_t_w_eq_l", hypotheses=list(hyps))

    lib = lib_of(build)
    result = check_claim(lib, lib["cancel"])
    assert result.verdict is Verdict.UNKNOWN
    assert "def-w" in result.message and "not known to be nonzero" in result.message
    ok = lib_of(lambda ch: build(ch, [ne(k), ne(s - t)]))
    assert check_claim(ok, ok["cancel"]).verdict is Verdict.PROVED


def test_soundness_an_inverted_matrix_needs_a_hypothesis():
    Q = matrix("Qs", r"\mathbf{Q}_s")

    def build(ch, hyps=()):
        ch.variable("var-Qs", Q, name="block")
        ch.claim(
            "inv", eq(MatMul(Q, Inverse(Q)), MatMul(Inverse(Q), Q)), name="inverse_commutes", hypotheses=list(hyps)
        )

    lib = lib_of(build)
    assert check_claim(lib, lib["inv"]).verdict is Verdict.UNKNOWN
    ok = lib_of(lambda ch: build(ch, [ne(Determinant(Q))]))
    assert check_claim(ok, ok["inv"]).verdict is Verdict.PROVED


# -- 4. empty ranges and vacuous hypotheses ---------------------------------------------------

j = symbols("j", integer=True)


def test_soundness_an_empty_range_is_a_located_error():
    with pytest.raises(LibraryError, match=rf"{HERE}:\d+: empty-range: the range of j is empty"):
        lib_of(lambda ch: ch.claim("empty-range", eq(j, -j), name="dropped_sign", ranges=[(j, 3, 1)]))


def test_soundness_index_hypotheses_that_exclude_every_value_are_an_error():
    lib = lib_of(lambda ch: ch.claim("vac", eq(j, j + 1), name="vacuous", ranges=[(j, 1, 3)], hypotheses=[gt(j, 5)]))
    result = check_claim(lib, lib["vac"])
    assert result.verdict is Verdict.ERROR and "exclude every index value" in result.message


def test_soundness_hypotheses_no_point_satisfies_are_an_error():
    lib = lib_of(lambda ch: ch.claim("vac", eq(x, x + 1), name="vacuous", hypotheses=[gt(x, 1), lt(x, 0)]))
    result = check_claim(lib, lib["vac"])
    assert result.verdict is Verdict.ERROR and "exclude every point" in result.message
    const = lib_of(lambda ch: ch.claim("c", eq(Integer(1), 1), name="one", hypotheses=[gt(x, 1), lt(x, 0)]))
    assert check_claim(const, const["c"]).verdict is Verdict.ERROR


# -- 5. nothing is skipped silently -------------------------------------------------------------


def write_package(root: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))


CHAPTER = """
    from sympy import symbols
    from litproof import Chapter, eq
    x, y = symbols("x y", real=True)
    c = Chapter("{name}")
    c.claim("{id}", eq((x + y) ** 2, {rhs}), name="square")
"""


def run_cli(root: Path, package: str, *args: str) -> tuple[int, str, str]:
    """Run ``python -m litproof verify`` in a fresh interpreter: ``(exit status, stdout, stderr)``."""
    files = ["--report", str(root / "report.json"), "--cache", str(root / "cache")]
    run = subprocess.run(
        [sys.executable, "-m", "litproof", "verify", "--package", package, "--quiet", *files, *args],
        cwd=root,
        capture_output=True,
        text=True,
        timeout=300,
    )
    return run.returncode, run.stdout, run.stderr


@pytest.fixture
def cli(monkeypatch, capsys):
    """Return a function that runs ``litproof verify`` in this process: ``(exit status, stdout, stderr)``.

    The status is ``cli.main``'s, which ``python -m litproof`` exits with (``run_cli`` runs that, for the
    subpackage test's slow variant). No interpreter starts. Chapters are registered by module name for the
    whole process, so each test's package has a name of its own; it stays imported for the test's later
    runs and is unloaded at the end.
    """
    from litproof import cli as command_line

    monkeypatch.setattr(sys, "path", list(sys.path))
    packages: set[str] = set()

    def run(root: Path, package: str, *args: str) -> tuple[int, str, str]:
        monkeypatch.chdir(root)
        packages.add(package)
        files = ["--report", str(root / "report.json"), "--cache", str(root / "cache")]
        status = command_line.main(["verify", "--package", package, "--quiet", *files, *args])
        out, err = capsys.readouterr()
        return status, out, err

    yield run
    for name in [m for m in sys.modules if m.split(".")[0] in packages]:
        del sys.modules[name]


@pytest.mark.parametrize("how", ["in this process", pytest.param("python -m litproof", marks=pytest.mark.slow)])
def test_soundness_a_chapter_in_a_subpackage_is_checked(tmp_path, cli, how):
    write_package(
        tmp_path,
        {
            "deep/__init__.py": "",
            "deep/sub/__init__.py": "",
            "deep/sub/deep.py": CHAPTER.format(name="deep", id="deep-false", rhs="x**2 + y**2"),
        },
    )
    status, out, err = cli(tmp_path, "deep") if how == "in this process" else run_cli(tmp_path, "deep")
    assert status == 1, out + err
    assert "FAIL deep-false" in out and "deep/sub/deep.py:6" in out


def test_soundness_an_unknown_only_id_exits_non_zero_with_suggestions(tmp_path, cli):
    write_package(
        tmp_path,
        {
            "suggest/__init__.py": "",
            "suggest/one.py": CHAPTER.format(name="one", id="square-id", rhs="x**2 + 2*x*y + y**2"),
        },
    )
    status, _, err = cli(tmp_path, "suggest", "--only", "sqare-id")
    assert status == 2
    assert "no item 'sqare-id'" in err and "square-id" in err


# -- 6. citations are checked ------------------------------------------------------------------


def chain(*steps, **kw):
    def build(ch):
        a = ch.define("def-a", scalar("ca"), x + y, name="a_def")
        ch.claim("lemma", eq(x + y, y + x), name="add_comm")
        ch.claim("wrong", eq(x * y, x + y), name="wrong_lemma", **kw)
        ch.derivation("d", 2 * a, [s(a) for s in steps], name="two_a")

    return build


def test_soundness_an_unknown_citation_is_a_located_error():
    with pytest.raises(LibraryError, match=rf"{HERE}:\d+: d/step-1 cites unknown id 'def-aa'; did you mean def-a"):
        lib_of(chain(lambda a: Step(2 * x + 2 * y, by=("def-aa",))))


def test_soundness_a_step_without_a_reason_is_a_located_error():
    with pytest.raises(LibraryError, match=rf"{HERE}:\d+: d/step-1 has no justification"):
        lib_of(chain(lambda a: Step(2 * x + 2 * y)))


def test_soundness_citing_a_statement_kept_as_printed_is_an_error():
    with pytest.raises(LibraryError, match="d/step-1 cites wrong, which is kept as printed"):
        lib_of(chain(lambda a: Step(2 * x + 2 * y, by=("def-a", "wrong")), as_printed=True, corrects="lemma"))


def test_soundness_citing_a_refuted_claim_makes_the_step_unknown(tmp_path):
    lib = lib_of(chain(lambda a: Step(2 * x + 2 * y, by=("def-a", "wrong"))))
    results = Verifier(lib, cache_dir=tmp_path).run()
    assert results["wrong"].verdict is Verdict.REFUTED
    assert (
        results["d/step-1"].verdict is Verdict.UNKNOWN
        and "cites wrong, which is REFUTED" in results["d/step-1"].message
    )
    assert results["d"].verdict is not Verdict.PROVED


def test_soundness_a_step_is_checked_from_what_it_cites():
    lib = lib_of(chain(lambda a: Step(2 * x + 2 * y, by=("lemma",))))
    result = check(lib, lib["d"])
    assert result.verdict is Verdict.UNKNOWN and "def-a" in result.message and "does not cite" in result.message
    cited = lib_of(chain(lambda a: Step(2 * x + 2 * y, by=("def-a",))))
    assert check(cited, cited["d"]).verdict is Verdict.PROVED


def test_soundness_a_citation_the_check_did_not_need_is_a_warning():
    lib = lib_of(chain(lambda a: Step(2 * x + 2 * y, by=("def-a", "lemma"))))
    step = lib["d"].step_claims()[0]
    result = check_claim(lib, step)
    assert result.verdict is Verdict.PROVED
    assert result.warnings == ["d/step-1 cites lemma, which the check did not need"]


def test_soundness_figure_uses_and_corrects_are_resolved():
    with pytest.raises(LibraryError, match="fig uses unknown id 'nowhere'"):
        lib_of(lambda ch: ch.figure("fig", lambda path: None, name="figure", uses=("nowhere",)))
    with pytest.raises(LibraryError, match="p corrects unknown id 'nothing'"):
        lib_of(lambda ch: ch.claim("p", eq(x, x + 1), name="printed", as_printed=True, corrects="nothing"))


# -- 7. notation collisions -----------------------------------------------------------------


def test_soundness_two_symbols_that_print_alike_are_an_error():
    def build(ch):
        ch.variable("var-ue", scalar("ue_n", r"\tilde{u}^{e}_f"), name="pixel_width")
        ch.variable("var-ve", scalar("ve_n", r"\tilde{u}^{e}_f"), name="pixel_height")

    with pytest.raises(LibraryError, match=r"var-ve \(ve_n\) prints as .*the same as var-ue"):
        lib_of(build)


# -- 9. the numeric second opinion -------------------------------------------------------------


def test_soundness_a_relative_difference_is_never_forgiven():
    lib = lib_of(lambda ch: ch.claim("tiny", eq(x / 10**12, (x + 1) / 10**12), name="tiny"))
    assert check_claim(lib, lib["tiny"]).verdict is Verdict.REFUTED
    assert judge_each("=", 2e-11, 2.1e-11) == -1  # float64 cannot tell: the precise evaluation must
    assert judge_each("=", Rational(2, 10**11), Rational(21, 10**12), precise=True) == 0
    assert judge_each("=", 1.0, 1.1) == 0
    assert judge_each("=", 1, 1 + Rational(2, 10**9), precise=True) == 0  # above RTOL: never equal
    assert judge_each("=", 1, 1 + Rational(1, 10**10), precise=True) == 1


def test_soundness_sampling_satisfies_linear_hypotheses():
    N = scalar("Nbig", positive=True)
    lib = lib_of(
        lambda ch: ch.claim("big", ge(N * N, 10**6), name="big", hypotheses=[ge(N, 1000)]),
        lambda ch: ch.claim("sum", gt(x + y, 50), name="sum", hypotheses=[gt(x + y, 50), le(x, 3)]),
    )
    for id in ("big", "sum"):
        result = check_claim(lib, lib[id])
        assert result.verdict is Verdict.PROVED and result.points == 24, (id, result.message)


def test_soundness_the_walked_numeric_check_honours_index_hypotheses():
    lib = lib_of(
        lambda ch: ch.claim(
            "off", eq(KroneckerDelta(j, 1), 0), name="off_diagonal", ranges=[(j, 1, 3)], hypotheses=[ge(j, 2)]
        )
    )
    assert check_claim(lib, lib["off"]).verdict is Verdict.PROVED


def test_soundness_true_claims_never_end_in_error():
    lib = lib_of(
        lambda ch: ch.claim("max", eq(Max(x, 2) + 0, Max(x, 2)), name="max"),
        lambda ch: ch.claim("fact", eq(factorial(5), 120), name="fact"),
        lambda ch: ch.claim("lc", eq(LeviCivita(1, 2, 4), 3), name="lc_outside"),
        lambda ch: ch.claim("cancel", eq((x + y) ** 2 - x**2 - 2 * x * y, y**2), name="cancel"),
    )
    for id in ("max", "fact", "lc", "cancel"):
        assert check_claim(lib, lib[id]).verdict is Verdict.PROVED, id


# -- 10. failures say where ----------------------------------------------------------------------


def test_soundness_a_failing_step_is_reported_at_its_own_line(tmp_path):
    def build(ch):
        a = ch.define("def-a", scalar("la"), x + y, name="a_def")
        ch.derivation(
            "d",
            2 * a,
            [
                Step(2 * x + 2 * y, by=("def-a",)),
                Step(2 * x + 3 * y, rule="a slip"),  # the line the report must name
            ],
            name="two_a",
        )

    lib = lib_of(build)
    results = Verifier(lib, cache_dir=tmp_path).run()
    line = next(
        n
        for n, text in enumerate(Path(__file__).read_text().splitlines(), 1)
        if "the line the report must name" in text
    )
    table = summary_table(lib, results, 0.0)
    assert "FAIL d/step-2: REFUTED" in table and f"tests/{HERE}:{line}" in table


# -- faults a hostile reviewer planted after the first round ---------------------------------------


def test_soundness_a_derivation_may_not_cite_itself_or_a_cycle():
    def own(ch):
        a = ch.define("def-a", scalar("oa"), x + y, name="a_def")
        ch.derivation("circ", 2 * a, [Step(2 * x + 2 * y, by=("def-a", "circ"))], name="two_a")

    with pytest.raises(LibraryError, match="circ/step-1 cites its own derivation circ"):
        lib_of(own)

    def loop(ch):
        a = ch.define("def-a", scalar("la2"), x + y, name="a_def")
        ch.derivation("A", 2 * a, [Step(2 * x + 2 * y, by=("def-a", "B"))], name="chain_a")
        ch.derivation("B", 3 * a, [Step(3 * x + 3 * y, by=("def-a", "A"))], name="chain_b")

    with pytest.raises(LibraryError, match="cite each other in a cycle: A -> B -> A"):
        lib_of(loop)


def test_soundness_a_step_is_rechecked_when_what_it_cites_changes():
    s_ = scalar("fs")

    def build(ch, lemma):
        ch.define("def-s", s_, x + y, name="s_def")
        ch.claim("c", lemma, name="lemma")
        ch.derivation("d", s_, [Step(x + y, by=("c",))], name="unfold")

    before = lib_of(lambda ch: build(ch, eq(s_, x + y)))
    after = lib_of(lambda ch: build(ch, eq(x + y, y + x)))
    step_before, step_after = before["d"].step_claims()[0], after["d"].step_claims()[0]
    assert before.fingerprint(step_before) != after.fingerprint(step_after)
    assert check_claim(after, step_after).verdict is Verdict.UNKNOWN


def test_soundness_a_cited_lemma_does_not_unfold_what_its_symbols_are_made_of():
    s_, q = scalar("ls"), scalar("lq")

    def build(ch):
        ch.define("def-s", s_, x + y, name="s_def")
        ch.define("def-q", q, s_**2, name="q_def")
        ch.claim("q-nonneg", ge(q, 0), name="q_nonneg")
        ch.derivation("d", s_, [Step(x + y, by=("q-nonneg",))], name="unfold")

    lib = lib_of(build)
    assert check_claim(lib, lib["d"].step_claims()[0]).verdict is Verdict.UNKNOWN


def test_soundness_poles_of_tan_and_log_need_hypotheses():
    from sympy import cos, log, sin, tan

    lib = lib_of(lambda ch: ch.claim("tan", eq(tan(x) * cos(x), sin(x)), name="tan_cos"))
    result = check_claim(lib, lib["tan"])
    assert result.verdict is Verdict.UNKNOWN and "cos(x)" in result.message
    # true wherever both sides are defined: never REFUTED at x = 0, where both are undefined
    undefined = lib_of(
        lambda ch: ch.claim("log", eq(x * log(x**2), 2 * x * log(abs(x))), name="log_abs", hypotheses=[ne(x)])
    )
    assert check_claim(undefined, undefined["log"]).verdict is not Verdict.REFUTED


def test_soundness_leaves_no_definition_declares_must_not_print_alike():
    xr, xp = symbols("hx", real=True), symbols("hx", positive=True)
    with pytest.raises(LibraryError, match="a reader could not tell them apart"):
        lib_of(lambda ch: ch.claim("c", lt(xr, xp + 1), name="c"))
    with pytest.raises(LibraryError, match="a reader could not tell them apart"):
        lib_of(
            lambda ch: (
                ch.variable("var-a1", scalar("al1", r"\alpha"), name="a1"),
                ch.variable("var-a2", scalar("al2", r"{\alpha}"), name="a2"),
            )
        )


def test_soundness_two_ids_with_one_page_anchor_are_an_error():
    def build(ch):
        a = ch.define("def-a", scalar("aa"), x + y, name="a_def")
        ch.claim("d-step-1", eq(a, a), name="same")
        ch.derivation("d", 2 * a, [Step(2 * x + 2 * y, by=("def-a",))], name="two_a")

    with pytest.raises(LibraryError, match="d/step-1 has the same page anchor as d-step-1"):
        lib_of(build)


def test_soundness_a_module_in_a_folder_without_init_is_an_error(tmp_path, cli):
    write_package(
        tmp_path,
        {
            "stray/__init__.py": "",
            "stray/extra/hidden.py": CHAPTER.format(name="hidden", id="hidden-false", rhs="x**2 + y**2"),
        },
    )
    status, _, err = cli(tmp_path, "stray")
    assert status == 2 and "stray/extra/hidden.py:1" in err and "never imported" in err


def test_soundness_a_chapter_whose_name_is_rebound_is_still_checked():
    import types

    module = types.ModuleType("rebinding")
    exec(
        "from sympy import symbols\nfrom litproof import Chapter, eq\nx = symbols('x', real=True)\n"
        "ch = Chapter('first')\nch.claim('first-false', eq(x, x + 1), name='false')\nch = Chapter('second')\n",
        module.__dict__,
    )
    assert "first-false" in Library.from_modules([module]).items


def test_soundness_an_empty_only_or_chapter_exits_non_zero(tmp_path, cli):
    write_package(
        tmp_path,
        {"empty/__init__.py": "", "empty/one.py": CHAPTER.format(name="one", id="sq", rhs="x**2 + 2*x*y + y**2")},
    )
    for args in (["--only"], ["--chapter", ""], ["--chapter", "one", "--only", "sq"]):
        assert cli(tmp_path, "empty", *args)[0] == 2, args


def test_soundness_a_mistyped_placeholder_in_the_strings_is_located(tmp_path):
    from mkdocs.exceptions import PluginError

    from litproof.mkdocs_plugin import load_strings

    text = (ROOT / "src" / "litproof" / "strings" / "en.yml").read_text(encoding="utf-8")  # the packaged defaults
    for good, bad, why in [
        ("{seconds}", "{secs}", "no field {secs}"),
        ("at {points} ", "at every ", "it must show {points}"),
    ]:
        key = "checked" if good == "{seconds}" else "falsifier"
        line = next(n for n, t in enumerate(text.splitlines(), 1) if t.startswith(f"{key}:"))
        broken = tmp_path / "en.yml"
        broken.write_text(
            "\n".join(t.replace(good, bad) if t.startswith(f"{key}:") else t for t in text.splitlines()),
            encoding="utf-8",
        )
        with pytest.raises(PluginError, match=rf"en.yml:{line}: the string '{key}': {re.escape(why)}"):
            load_strings(str(broken))


def test_soundness_a_forged_proved_of_a_claim_false_at_zero_is_caught(tmp_path):
    lib = lib_of(
        lambda ch: ch.claim("nz", ne(x * y, 0), name="product_nonzero"),
        lambda ch: ch.claim("pos", gt(x**2, 0), name="square_positive"),
    )
    for id in ("nz", "pos"):
        key, meta = cache_key(lib, lib[id]), cache_meta(lib, lib[id], 24)
        (tmp_path / f"{key}.json").write_text(
            json.dumps({"key": key, "meta": meta, "result": {"id": id, "verdict": "PROVED", "points": 24}})
        )
    results = Verifier(lib, cache_dir=tmp_path).run()
    assert results["nz"].verdict is Verdict.REFUTED and results["pos"].verdict is Verdict.REFUTED


def test_soundness_a_forged_walked_refutation_outside_its_hypotheses_is_rechecked(tmp_path):
    i = symbols("wi", integer=True)
    lib = lib_of(
        lambda ch: ch.claim(
            "ok", eq(KroneckerDelta(i, j), KroneckerDelta(j, i)), name="sym", ranges=[(i, 1, 3), (j, 1, 3)]
        ),
        lambda ch: ch.claim(
            "off",
            eq(KroneckerDelta(i, j), 0),
            name="off",
            ranges=[(i, 1, 3), (j, 1, 3)],
            hypotheses=[ne(i, j)],
            as_printed=True,
            corrects="ok",
        ),
    )
    key, meta = cache_key(lib, lib["off"]), cache_meta(lib, lib["off"], 24)
    forged = {"id": "off", "verdict": "REFUTED", "counterexample": {"wi": "1", "j": "1"}}
    (tmp_path / f"{key}.json").write_text(json.dumps({"key": key, "meta": meta, "result": forged}))
    assert Verifier(lib, cache_dir=tmp_path).run()["off"].verdict is Verdict.PROVED


def test_soundness_cancellation_in_float64_is_not_an_engine_disagreement():
    big = Integer(10) ** 20
    lib = lib_of(
        lambda ch: ch.claim("big", eq((big * x + 1) ** 2 - (big * x) ** 2, 2 * big * x + 1), name="cancel_big")
    )
    assert check_claim(lib, lib["big"]).verdict is Verdict.PROVED


def test_soundness_derivation_ranges_may_be_a_list():
    def build(ch):
        ch.derivation(
            "d",
            KroneckerDelta(j, j),
            [Step(Integer(1), rule="a delta on its diagonal")],
            name="diag",
            ranges=[(j, 1, 3)],
        )

    assert check(lib_of(build), lib_of(build)["d"]).verdict is Verdict.PROVED


# -- 11. nothing that checks nothing; the paper's numbering is a closed list -------------------------


def test_soundness_a_claim_that_checks_nothing_is_a_located_error_at_load(tmp_path, cli):
    # SymPy cancels a / b * b to a as it builds it: the checker would see a = a and no divisor, PROVED
    text = CHAPTER.format(name="cancelled", id="cancelled", rhs="x**2 + 2*x*y + y**2")
    text += "    c.claim('a-over-b-times-b', eq(x / y * y, x), name='quotient_times_divisor')\n"
    write_package(tmp_path, {"taut/__init__.py": "", "taut/ch.py": text})
    status, out, err = cli(tmp_path, "taut")
    assert status == 2, out + err
    assert "taut/ch.py:7: a-over-b-times-b: both sides are x once SymPy has built them" in err
    assert "Write the division as a definition" in err


NUMBERED = """
    from sympy import symbols
    from litproof import Chapter, eq
    x, y = symbols("x y", real=True)
    c = Chapter("ch")
    c.claim("eq-1", eq((x + y) ** 2, x**2 + 2*x*y + y**2), name="square", label="(1)")
    c.claim("eq-1-diff", eq((x - y) ** 2, x**2 - 2*x*y + y**2), name="square_of_difference", label="(1a)")
    c.claim("eq-2", eq((x + y) * (x - y), x**2 - y**2), name="difference_of_squares", label="(2)")
    c.claim("eq-2-printed", eq((x + y) * (x - y), x**2 + y**2), name="printed", label="(2), as printed",
            as_printed=True, corrects="eq-2")
"""

TABLE = """
- at: "eq. (1)"
  section: ch
  eq: "(1)"
  says: "Two squares."
  ids: [eq-1, eq-1-diff]
  status: checked
- at: "eq. (2)"
  section: ch
  eq: "(2)"
  says: "The difference of two squares, printed with a plus."
  ids: [eq-2-printed, eq-2]
  status: corrected
"""

NUMBERING_FAULTS = {
    # fault: (file, old, new, the located message)
    "two items share a label": (
        "ch.py",
        'label="(1a)"',
        'label="(1)"',
        r"ch\.py:7: eq-1-diff carries the label \(1\), like eq-1",
    ),
    "a typo matches no other label": (
        "ch.py",
        'label="(1a)"',
        'label="(1b)"',
        r"ch\.py:7: eq-1-diff: the label \(1b\) skips \(1a\)",
    ),
    "a number the paper does not print": (
        "ch.py",
        'label="(1a)"',
        'label="(3)"',
        r"ch\.py:7: eq-1-diff: the label \(3\): the paper prints no number \(3\)",
    ),
    "a label the table gives to another id": (
        "ch.py",
        'name="square", label="(1)"',
        'name="square"',
        r"reading\.yaml:1: the row for \(1\) names no item labelled \(1\)",
    ),
    "a checked row names an unrelated id": (
        "reading.yaml",
        "ids: [eq-1, eq-1-diff]",
        "ids: [eq-2]",
        r"reading\.yaml:1: the row for \(1\) names no item labelled \(1\): eq-2",
    ),
    "a printed label off its correction": (
        "ch.py",
        'label="(2), as printed"',
        'label="(1), as printed"',
        r"ch\.py:9: eq-2-printed is labelled \(1\), as printed but corrects eq-2, labelled \(2\)",
    ),
    "corrects an unrelated claim": (
        "ch.py",
        'label="(2), as printed",\n        as_printed=True, corrects="eq-2"',
        'as_printed=True, corrects="eq-1"',
        r"ch\.py:9: eq-2-printed corrects eq-1, but no row of .*reading\.yaml names both",
    ),
    "a paper label on a claim refuted on purpose": (
        "ch.py",
        'name="square_of_difference", label="(1a)"',
        'name="square_of_difference", label="(1a)", expect="REFUTED"',
        r"ch\.py:7: eq-1-diff carries the paper's label \(1a\) but expect='REFUTED'",
    ),
    "a paper label on a claim expected unknown": (
        "ch.py",
        'label="(1)"',
        'label="(1)", expect="UNKNOWN"',
        r"ch\.py:6: eq-1 carries the paper's label \(1\) but expect='UNKNOWN'",
    ),
    "a row whose eq is not a number": (
        "reading.yaml",
        'eq: "(2)"',
        'eq: "(2b)"',
        r"reading\.yaml:7: eq '\(2b\)' is not one of the paper's numbers",
    ),
}


@pytest.mark.parametrize("fault", ["as written", *NUMBERING_FAULTS])
def test_soundness_the_paper_numbering_is_held_to_the_reading_table(tmp_path, cli, fault):
    files = {"ch.py": textwrap.dedent(NUMBERED), "reading.yaml": textwrap.dedent(TABLE).lstrip("\n")}
    if fault != "as written":
        where, old, new, message = NUMBERING_FAULTS[fault]
        assert old in files[where]
        files[where] = files[where].replace(old, new)
    package = "numbered_" + re.sub(r"\W", "_", fault)
    write_package(tmp_path, {f"{package}/__init__.py": "", **{f"{package}/{k}": v for k, v in files.items()}})
    status, out, err = cli(tmp_path, package)
    if fault == "as written":
        assert status == 0, out + err
    else:
        assert status == 2, out + err
        assert re.search(rf"{package}/{message}", err), err


def _book_copy(tmp_path: Path, package: str, where: str, old: str, new: str) -> None:
    """Copy the notes' content into ``tmp_path/package``, with one planted edit."""
    shutil.copytree(ROOT / "derivations", tmp_path / package, ignore=shutil.ignore_patterns("__pycache__"))
    path = tmp_path / package / where
    text = path.read_text(encoding="utf-8")
    assert text.count(old) == 1, f"{where}: {old!r}"
    path.write_text(text.replace(old, new), encoding="utf-8")


BOOK_FAULTS = {
    "(1e) mistyped (1f)": (
        "ch1_pinhole.py",
        'label="(1e)"',
        'label="(1f)"',
        r"ch1_pinhole\.py:\d+: eq-1-v-general: the label \(1f\) skips \(1e\)",
    ),
    "(7) moved onto (8)": (
        "ch1_pinhole.py",
        'label="(8)"',
        'label="(7)"',
        r"ch1_pinhole\.py:\d+: eq-8 carries the label \(7\), like eq-7",
    ),
    "the row of (7) names eq-8": (
        "reading.yaml",
        "  ids: [eq-7]\n",
        "  ids: [eq-8]\n",
        r"reading\.yaml:\d+: the row for \(7\) names no item labelled \(7\): eq-8",
    ),
    "(1) refuted on purpose": (
        "ch1_pinhole.py",
        'name="u_eq_g_mul_ratio_of_projections", label="(1)"',
        'name="u_eq_g_mul_ratio_of_projections", label="(1)", expect="REFUTED"',
        r"ch1_pinhole\.py:\d+: eq-1-u carries the paper's label \(1\) but expect='REFUTED'",
    ),
    "(22) for two columns of F": (  # issue 19, hole 48: an index range narrower than the matrix it indexes
        "ch4_second_method.py",
        "ranges=[(j, 1, 3), (l, 1, 3)]",
        "ranges=[(j, 1, 3), (l, 1, 2)]",
        r"ch4_second_method\.py:\d+: eq-22: l runs from 1 to 2 in its ranges, but it indexes F__c\[j, l\], an entry of "
        r"a 3 x 3 MatrixSymbol",
    ),
    "(23a) for two columns of [p]x": (
        "ch4_second_method.py",
        "ranges=[(j, 1, 3), (k, 1, 3)],\n)\nc.claim(",
        "ranges=[(j, 1, 3), (k, 1, 2)],\n)\nc.claim(",
        r"ch4_second_method\.py:\d+: eq-23-skew: k runs from 1 to 2 in its ranges",
    ),
    "eq-16 as printed corrects eq-22": (
        "ch4_second_method.py",
        'corrects="eq-16-triple"',
        'corrects="eq-22"',
        r"ch4_second_method\.py:\d+: eq-16-as-printed is labelled \(16a\), as printed but corrects eq-22",
    ),
    "k! < k^k corrects adj": (
        "ch6_levi_civita.py",
        'corrects="lc-fewer"',
        'corrects="a15-adj"',
        r"ch6_levi_civita\.py:\d+: lc-fewer-as-printed corrects a15-adj, but no row",
    ),
}


@pytest.mark.parametrize("fault", BOOK_FAULTS)
def test_soundness_a_numbering_fault_planted_in_the_notes_stops_make_verify(tmp_path, cli, fault):
    """The same checks on a copy of the notes themselves, not only on a planted toy."""
    where, old, new, message = BOOK_FAULTS[fault]
    package = "book_" + re.sub(r"\W", "_", fault)
    _book_copy(tmp_path, package, where, old, new)
    status, out, err = cli(tmp_path, package)
    assert status == 2, out + err
    assert re.search(rf"{package}/{message}", err), err


STATUS_FAULTS = {
    # fault: (file, old, new, the located message, or None where the table is right)
    "a corrected row marked checked": (
        "reading.yaml",
        "  ids: [eq-2-printed, eq-2]\n  status: corrected",
        "  ids: [eq-2-printed, eq-2]\n  status: checked",
        r"reading\.yaml:7: the row at 'eq\. \(2\)' has status checked, but eq-2-printed, labelled \(2\), as printed, "
        r"\(.*ch\.py:9\) is REFUTED",
    ),
    "a checked row names a refuted statement": (
        "reading.yaml",
        "ids: [eq-1, eq-1-diff]",
        "ids: [eq-1, eq-1-diff, eq-2-printed]",
        r"reading\.yaml:1: the row at 'eq\. \(1\)' has status checked, but eq-2-printed",
    ),
    "a witness refuted on purpose in a checked row": (
        "ch.py",
        'c.claim("eq-2",',
        'c.claim("witness", eq(x + y, x), name="witness", expect="REFUTED")\nc.claim("eq-2",',
        None,
    ),
}


DEPARTED = """
    from sympy import symbols
    from litproof import Chapter, eq
    x, y = symbols("x y", real=True)
    c = Chapter("ch")
    c.claim("sq", eq((x + y) ** 2, x**2 + 2*x*y + y**2), name="square")
    c.claim("sq-diff", eq((x - y) ** 2, x**2 - 2*x*y + y**2), name="square_of_difference")
    c.departure("dep-sq", title="Both squares", printed=None, used=None, why="The paper writes one.", uses=USES)
"""

#: another chapter's claim, about something else: a departure's uses from its own chapter are about its part of the
#: paper; one from elsewhere must share a symbol, a number or a dependency with the others
ELSEWHERE = """
    from sympy import symbols
    from litproof import Chapter, eq
    z = symbols("z", real=True)
    c = Chapter("ch2")
    c.claim("other", eq((z + 1) ** 2, z**2 + 2*z + 1), name="square_plus_one")
"""


@pytest.mark.parametrize(
    ("uses", "message"),
    [
        ('("sq", "sq-diff")', None),
        (
            '("sq", "other")',
            r"ch\.py:8: dep-sq uses other \(.*ch2\.py:6\), which shares no symbol, number or dependency",
        ),
        ('("sq", "sq-diff", "other")', r"ch\.py:8: dep-sq uses other \(.*ch2\.py:6\)"),
    ],
)
def test_soundness_a_departure_that_names_an_unrelated_claim_fails_make_verify(tmp_path, cli, uses, message):
    package = "departed_" + re.sub(r"\W", "_", uses)
    files = {f"{package}/__init__.py": "", f"{package}/ch.py": DEPARTED.replace("USES", uses)}
    write_package(tmp_path, {**files, f"{package}/ch2.py": ELSEWHERE})
    status, out, err = cli(tmp_path, package)
    if message is None:
        assert status == 0 and "shares no symbol" not in err, out + err
    else:
        assert status == 0 and re.search(rf"warning: .*{package}/{message}", err), out + err


@pytest.mark.parametrize("fault", STATUS_FAULTS)
def test_soundness_a_row_status_the_verdicts_contradict_fails_make_verify(tmp_path, cli, fault):
    """A row marked checked names only what holds (a witness refuted on purpose aside): said after the run."""
    files = {"ch.py": textwrap.dedent(NUMBERED), "reading.yaml": textwrap.dedent(TABLE).lstrip("\n")}
    where, old, new, message = STATUS_FAULTS[fault]
    if where == "ch.py":
        files["reading.yaml"] = files["reading.yaml"].replace("[eq-1, eq-1-diff]", "[eq-1, eq-1-diff, witness]")
    assert old in files[where]
    files[where] = files[where].replace(old, new)
    package = "status_" + re.sub(r"\W", "_", fault)
    write_package(tmp_path, {f"{package}/__init__.py": "", **{f"{package}/{k}": v for k, v in files.items()}})
    status, out, err = cli(tmp_path, package)
    if message is None:
        assert status == 0, out + err
    else:
        assert status == 1, out + err
        assert re.search(rf"{package}/{message}", err), err


# -- 12. the cache says what it rejected -------------------------------------------------------------

MANY = """
    from sympy import symbols
    from litproof import Chapter, eq
    x, y = symbols("x y", real=True)
    c = Chapter("many")
    c.claim("false", eq((x + y) ** 2, x**2 + y**2), name="square_wrong", as_printed=True, corrects="true")
    c.claim("true", eq((x + y) ** 2, x**2 + 2*x*y + y**2), name="square_right")
    for n in range(2, 36):  # enough claims for the cache to be read on worker processes, as the notes' are
        c.claim(f"power-{n}", eq((x + 1) ** n - (x + 1) ** (n - 1), x * (x + 1) ** (n - 1)), name=f"power_{n}")
"""


def test_soundness_the_summary_and_the_report_say_what_the_cache_rejected(tmp_path, cli):
    write_package(tmp_path, {"forged/__init__.py": "", "forged/many.py": MANY})
    status, out, err = cli(tmp_path, "forged")
    assert status == 0 and "warning: the proof cache" not in out, out + err
    from litproof.settings import Settings

    lib = Settings.load(tmp_path, package="forged").library()
    cache = tmp_path / "cache"
    # a forged PROVED of the printed statement, with the right key and metadata: served, fails re-confirmation
    claim = lib["false"]
    key, meta = cache_key(lib, claim), cache_meta(lib, claim, 24)
    forged = {"id": "false", "verdict": "PROVED", "points": 24}
    (cache / f"{key}.json").write_text(json.dumps({"key": key, "meta": meta, "result": forged}))
    # an entry with the right key and another engine digest recorded: dropped for the mismatch
    path = cache / f"{cache_key(lib, lib['power-7'])}.json"
    entry = json.loads(path.read_text())
    entry["meta"]["engine"] = "0.0.0+forged"
    path.write_text(json.dumps(entry))
    status, out, err = cli(tmp_path, "forged")
    assert status == 0, out + err  # both were checked afresh, and are what they must be
    warnings = [line for line in out.splitlines() if line.startswith("warning: the proof cache")]
    assert len(warnings) == 2, out
    assert "entry for false was dropped: a cached PROVED did not re-confirm" in warnings[0]
    assert warnings[0].endswith("(forged/many.py:6)")
    assert "entry for power-7 was dropped: the entry's engine is \"0.0.0+forged\", this run's" in warnings[1]
    assert warnings[1].endswith("(forged/many.py:9)")
    report = json.loads((tmp_path / "report.json").read_text())
    rejected = {r["id"]: r for r in report["cache_rejected"]}
    assert set(rejected) == {"false", "power-7"} and rejected["power-7"]["source"] == "forged/many.py:9"
    by_id = {e["id"]: e for e in report["items"]}
    assert "did not re-confirm" in by_id["false"]["cache_rejected"] and by_id["true"]["cache_rejected"] is None
    status, out, err = cli(tmp_path, "forged")  # the fresh entries stored are served, and say nothing
    assert status == 0 and "warning: the proof cache" not in out, out + err
    assert json.loads((tmp_path / "report.json").read_text())["cache_rejected"] == []


# -- 13. everything the proof used is printed with the claim ---------------------------------------------


def _drawer(lib: Library, id: str) -> str:
    """Render claim ``id`` as a page shows it, and return its proof drawer."""
    from litproof.render import PageContext, render_page
    from litproof.words import load_strings

    strings = load_strings(ROOT / "docs" / "strings" / "en.yml")
    results = {id: check(lib, lib[id])}
    assert results[id].verdict is Verdict.PROVED
    out, _ = render_page(f"```claim\n{id}\n```\n", PageContext(lib, results, strings, "page.md"))
    return out[out.index('<details class="lp-proof"') :]


def test_soundness_an_assumption_the_proof_used_is_printed_in_its_drawer():
    from sympy import sqrt

    pos, nz = scalar("ppos", "p", positive=True), scalar("znz", "z", nonzero=True)
    lib = lib_of(
        lambda ch: ch.claim("root", eq(sqrt(pos**2), pos), name="root_of_square"),  # true only for x >= 0
        lambda ch: ch.claim("ratio", eq(nz * (1 / nz + 1), 1 + nz), name="ratio_is_one"),  # 1 / z needs z != 0
        lambda ch: ch.claim("plain", eq((x + y) ** 2, x**2 + 2 * x * y + y**2), name="square_of_sum"),
    )
    root = _drawer(lib, "root")
    assert "No hypotheses were needed" not in root
    assert "Assumed of its symbols, as they are declared:" in root and "p &gt; 0" in root, root
    assert r"z \neq 0" in _drawer(lib, "ratio")
    assert "No hypotheses were needed" in _drawer(lib, "plain")  # real=True, every scalar's, is not repeated
    prime = scalar("qprime", "q", prime=True)
    odd = lib_of(lambda ch: ch.claim("odd", eq((prime + 1) ** 2, prime**2 + 2 * prime + 1), name="square_of_next"))
    assert "is declared prime" in _drawer(odd, "odd")  # an assumption with no sign or set prints in words


def test_soundness_the_size_a_matrix_identity_holds_for_is_printed_in_its_drawer():
    a, b = matrix("A1", "A", 1, 1), matrix("B1", "B", 1, 1)
    lib = lib_of(lambda ch: ch.claim("commute", eq(a * b, b * a), name="one_by_one_matrices_commute"))
    drawer = _drawer(lib, "commute")
    assert "Sizes:" in drawer and "No hypotheses were needed" not in drawer
    assert r"A, B \in \mathbb{R}^{1 \times 1}" in drawer, drawer


def test_soundness_the_notes_print_the_assumptions_their_proofs_use():
    """On the notes themselves: g_f is l_f / (u_f N), three symbols declared positive."""
    from litproof.settings import Settings

    lib = Settings.load(ROOT).library()
    drawer = _drawer(lib, "g-positive")
    assert "No hypotheses were needed" not in drawer
    for tex in (r"l_f &gt; 0", r"N &gt; 0", r"\tilde{u}^{e}_f &gt; 0"):
        assert tex in drawer, (tex, drawer)


# -- issue 19, hole 16: a derivation is PROVED only when every one of its steps is ---------------------

STEP_VERDICTS = (Verdict.PROVED, Verdict.REFUTED, Verdict.UNKNOWN, Verdict.ERROR)


def _combined(verdicts):
    """The rule, written from the README, not from verdict.aggregate: ERROR wins, then PROVED
    only if all steps are PROVED, then REFUTED if any step is, else UNKNOWN (no steps: UNKNOWN)."""
    if Verdict.ERROR in verdicts:
        return Verdict.ERROR
    if verdicts and all(v is Verdict.PROVED for v in verdicts):
        return Verdict.PROVED
    if Verdict.REFUTED in verdicts:
        return Verdict.REFUTED
    return Verdict.UNKNOWN


def test_soundness_a_derivation_is_proved_only_when_every_step_is():
    import inspect
    import itertools

    from litproof.verdict import Result, aggregate

    def build(ch):
        a = ch.define("def-a", scalar("ag"), x + y, name="a_def")
        ch.derivation("d", 2 * a, [Step(2 * x + 2 * y, by=("def-a",))], name="two_a")

    item = lib_of(build)["d"]
    where = f"{Path(inspect.getsourcefile(aggregate)).relative_to(ROOT)}:{inspect.getsourcelines(aggregate)[1]}"
    wrong = []
    for n in range(0, 4):
        for mix in itertools.product(STEP_VERDICTS, repeat=n):
            steps = [Result(id=f"d/step-{k}", verdict=v) for k, v in enumerate(mix, 1)]
            got = aggregate(item, steps).verdict
            if got is not _combined(list(mix)):
                wrong.append(f"steps {[v.value for v in mix]}: {got.value}, expected {_combined(list(mix)).value}")
    assert not wrong, f"{where} (aggregate) combines steps wrongly:\n  " + "\n  ".join(wrong)


def test_soundness_a_derivation_with_one_failing_step_is_not_counted_proved(tmp_path):
    def build(ch):
        a = ch.define("def-a", scalar("ah"), x + y, name="a_def")
        ch.derivation(
            "d",
            2 * a,
            [Step(2 * x + 2 * y, by=("def-a",)), Step(2 * x + 3 * y, rule="a slip"), Step(2 * x + 3 * y, rule="same")],
            name="two_a",
        )

    lib = lib_of(build)
    results = Verifier(lib, cache_dir=tmp_path).run()
    steps = [results[f"d/step-{n}"].verdict for n in (1, 2, 3)]
    assert steps == [Verdict.PROVED, Verdict.REFUTED, Verdict.PROVED]
    assert results["d"].verdict is Verdict.REFUTED, f"derivation d ({lib['d'].source}) is {results['d'].verdict.value}"


# -- issue 19, hole 38: a cached refutation is re-confirmed down to the values the page prints ------------


@pytest.mark.parametrize(
    ("field", "forged", "says"),
    [
        ("lhs_value", "1/4", "the cached left side at the counterexample is 1/4"),  # the hostile tester's kind
        ("rhs_value", "2", "the cached right side at the counterexample is 2"),  # mine: the other side
    ],
)
def test_soundness_cache_a_refuted_entry_with_other_printed_values_is_rechecked(tmp_path, field, forged, says):
    lib = lib_of(false_claim)
    first = Verifier(lib, cache_dir=tmp_path).run()["false"]
    assert first.verdict is Verdict.REFUTED and first.lhs_value is not None
    entries = [(p, json.loads(p.read_text())) for p in tmp_path.rglob("*.json")]
    entry = next(p for p, d in entries if isinstance(d, dict) and d.get("result", {}).get("id") == "false")
    data = json.loads(entry.read_text())
    assert data["result"][field] != forged
    data["result"][field] = forged
    entry.write_text(json.dumps(data))
    again = Verifier(lib, cache_dir=tmp_path).run()["false"]
    assert again.verdict is Verdict.REFUTED and not again.cached
    assert getattr(again, field) == getattr(first, field)  # checked afresh: the page prints the true values
    assert again.cache_rejected and says in again.cache_rejected, again.cache_rejected


# -- issue 19, hole 7: a step that unfolds a definition it names cites that definition ----------------------


@pytest.mark.parametrize(
    ("cites", "warned"),
    [
        (("def-a",), False),
        (("def-b",), True),  # b := 2 a reaches a, but the step names a, not b (the hostile tester's kind)
        (("def-b", "def-a"), False),
    ],
)
def test_soundness_a_citation_that_only_reaches_the_definition_unfolded_is_a_warning(cites, warned):
    def build(ch):
        a = ch.define("def-a", scalar("ca"), x + y, name="a_def")
        ch.define("def-b", scalar("cb"), 2 * a, name="b_def")
        ch.derivation("d", 3 * a, [Step(3 * x + 3 * y, by=cites)], name="three_a")

    lib = lib_of(build)
    step = lib["d"].step_claims()[0]
    result = check_claim(lib, step)
    assert result.verdict is Verdict.PROVED
    said = [w for w in result.warnings if "unfolds def-a, which it names, but cites def-b" in w]
    assert bool(said) == warned, result.warnings
