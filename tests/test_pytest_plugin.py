"""The pytest plugin: items named by claim id, located failures, no engine traceback."""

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


def make_project(pytester):
    pytester.makeini("[pytest]\nlitproof_package = content\naddopts = -p no:cacheprovider\n")
    pytester.mkpydir("content")
    pytester.path.joinpath("content", "ch.py").write_text(CONTENT)


def test_items_are_named_by_claim_id(pytester):
    make_project(pytester)
    result = pytester.runpytest_subprocess("content", "--collect-only", "-q")
    result.stdout.fnmatch_lines(["content/ch.py::good", "content/ch.py::bad", "content/ch.py::printed"])


def test_a_false_claim_fails_located_with_counterexample(pytester):
    make_project(pytester)
    result = pytester.runpytest_subprocess("content", "-q")
    result.assert_outcomes(passed=2, failed=1)
    out = result.stdout.str()
    assert "claim bad (square_of_sum_wrong) is REFUTED, expected PROVED" in out
    assert "defined at content/ch.py:8" in out or "content/ch.py:8" in out
    assert "residual: lhs - rhs = 2*x*y" in out
    assert "counterexample: x = " in out
    assert "Traceback" not in out and "checker.py" not in out


def test_one_proof_can_be_selected(pytester):
    make_project(pytester)
    result = pytester.runpytest_subprocess("content", "-q", "-k", "good")
    result.assert_outcomes(passed=1, deselected=2)
