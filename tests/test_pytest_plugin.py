"""The pytest plugin: items named by claim id, located failures, no engine traceback.

Each test runs pytest in this process (``runpytest_inprocess``: no interpreter to start, SymPy is
already imported) on a content package of its own name: chapters are registered by module name
for the whole process, so two runs of one package name would see each other's claims.
"""

from __future__ import annotations

pytest_plugins = ["pytester"]

CONTENT = """
from sympy import symbols
from litproof import Chapter, eq

x, y = symbols("x y", real=True)
chapter = Chapter("demo")
chapter.claim("good", eq((x + y) ** 2, x**2 + 2*x*y + y**2), name="square_of_sum")
chapter.claim("bad", eq((x + y) ** 2, x**2 + y**2), name="square_of_sum_wrong")
chapter.claim("printed", eq(x + x, 3 * x), name="double_wrong", as_printed=True, corrects="good")
"""


def make_project(pytester, package):
    pytester.makeini(f"[pytest]\nlitproof_package = {package}\naddopts = -p no:cacheprovider\n")
    pytester.mkpydir(package)
    pytester.path.joinpath(package, "ch.py").write_text(CONTENT)


def test_items_are_named_by_claim_id(pytester):
    make_project(pytester, "named")
    result = pytester.runpytest_inprocess("named", "--collect-only", "-q")
    result.stdout.fnmatch_lines(["named/ch.py::good", "named/ch.py::bad", "named/ch.py::printed"])


def test_a_false_claim_fails_located_with_counterexample(pytester):
    make_project(pytester, "located")
    result = pytester.runpytest_inprocess("located", "-q")
    result.assert_outcomes(passed=2, failed=1)
    out = result.stdout.str()
    assert "claim bad (square_of_sum_wrong) is REFUTED, expected PROVED" in out
    assert "defined at located/ch.py:8" in out or "located/ch.py:8" in out
    assert "residual: lhs - rhs = 2*x*y" in out
    assert "counterexample: x = " in out
    assert "Traceback" not in out and "checker.py" not in out


def test_one_proof_can_be_selected(pytester):
    make_project(pytester, "selected")
    result = pytester.runpytest_inprocess("selected", "-q", "-k", "good")
    result.assert_outcomes(passed=1, deselected=2)
