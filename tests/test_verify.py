"""The verifier: cache keys, invalidation, the fresh switch, pruning, the report."""

from __future__ import annotations

import json

from sympy import symbols

from litproof import Chapter, Library, Verdict, eq, scalar
from litproof.verify import Verifier, failures, summary_table, write_report

x, y = symbols("x y", real=True)


def library():
    ch = Chapter("t")
    a = ch.define("def-a", scalar("va_verify"), x + y, name="a_def")
    ch.claim("uses-a", eq(2 * a, 2 * x + 2 * y), name="two_a")
    ch.claim("no-a", eq(x * y, y * x), name="commute")
    ch.claim("printed", eq(x + x, 3 * x), name="wrong", as_printed=True, corrects="no-a")
    return Library([ch])


def test_unchanged_claims_come_from_the_cache(tmp_path):
    lib = library()
    first = Verifier(lib, cache_dir=tmp_path).run()
    assert not any(r.cached for r in first.values() if r.verdict != Verdict.DEFINED)
    second = Verifier(lib, cache_dir=tmp_path).run()
    assert all(second[i].cached for i in ("uses-a", "no-a", "printed"))


def test_changing_a_definition_rechecks_exactly_its_dependents(tmp_path):
    lib = library()
    Verifier(lib, cache_dir=tmp_path).run()
    changed = lib.with_definition("def-a", x - y)
    results = Verifier(changed, cache_dir=tmp_path).run()
    assert not results["uses-a"].cached
    assert results["uses-a"].verdict is Verdict.REFUTED
    assert results["no-a"].cached
    assert [r.id for r in failures(changed, results)] == ["uses-a"]


def test_fresh_ignores_the_cache(tmp_path):
    lib = library()
    Verifier(lib, cache_dir=tmp_path).run()
    results = Verifier(lib, cache_dir=tmp_path, use_cache=False).run()
    assert not any(r.cached for r in results.values())


def test_stale_entries_are_pruned(tmp_path):
    lib = library()
    Verifier(lib, cache_dir=tmp_path).run()
    before = set(tmp_path.glob("*.json"))
    changed = lib.with_definition("def-a", x - y)
    Verifier(changed, cache_dir=tmp_path).run()
    after = set(tmp_path.glob("*.json"))
    assert len(after) == len(before)
    assert before != after


def test_an_engine_edit_and_its_revert_cost_one_cold_run(tmp_path, monkeypatch):
    # the engine digest is part of every key: an edit makes every entry unusable; reverting it must find the
    # entries of the digest before warm, so the prune keeps them; a third digest then drops them
    import litproof.verify as v

    lib, claims = library(), ("uses-a", "no-a", "printed")

    def run_under(digest):
        monkeypatch.setattr(v, "engine_digest", lambda: digest)
        results = Verifier(lib, cache_dir=tmp_path).run()
        return [results[i].cached for i in claims]

    assert run_under("A") == [False] * 3
    assert run_under("B") == [False] * 3  # the edit: one cold run
    assert run_under("A") == [True] * 3, "the revert found its entries pruned: a second cold run"
    assert run_under("C") == [False] * 3
    engines = {json.loads(f.read_text())["meta"]["engine"] for f in tmp_path.glob("*.json") if f.name != v.DIGESTS_FILE}
    assert engines == {"A", "C"}  # B is older than the previous digest: gone
    assert json.loads((tmp_path / v.DIGESTS_FILE).read_text()) == ["A", "C"]


def test_as_printed_must_be_refuted(tmp_path):
    lib = library()
    results = Verifier(lib, cache_dir=tmp_path).run()
    assert results["printed"].verdict is Verdict.REFUTED
    assert failures(lib, results) == []


def test_report_has_one_entry_per_item(tmp_path):
    lib = library()
    results = Verifier(lib, cache_dir=tmp_path / "c").run()
    report = write_report(lib, results, tmp_path / "report.json", 0.5)
    data = json.loads((tmp_path / "report.json").read_text())
    assert data == report
    ids = [e["id"] for e in data["items"]]
    assert ids == ["def-a", "uses-a", "no-a", "printed"]
    entry = data["items"][3]
    assert entry["verdict"] == "REFUTED" and entry["counterexample"] and entry["as_printed"]
    assert data["items"][1]["depends_on"] == ["def-a"]
    for key in ("id", "name", "label", "chapter", "kind", "verdict", "seconds", "depends_on", "counterexample"):
        assert key in entry
    assert "PROVED" in summary_table(lib, results, 0.5)


def test_a_cached_counterexample_is_values_in_the_order_it_was_found_in(tmp_path):
    # deciding never prints: a counterexample is exact values by symbol name (sorted, as the checker gives them),
    # and the cache, which writes sorted keys, hands them back in that order; no TeX is stored
    from litproof.checker import Result
    from litproof.verify import ProofCache

    result = Result("c", Verdict.REFUTED, counterexample={"l_f": "3", "ue_f": "-1/2"}, lhs_value="Matrix([[1], [2]])")
    cache = ProofCache(tmp_path)
    cache.put("k", result)
    back = cache.get("k")
    assert back is not None and list(back.counterexample.items()) == [("l_f", "3"), ("ue_f", "-1/2")]
    assert "latex" not in (tmp_path / "k.json").read_text()


def test_the_cache_says_why_it_drops_an_entry_filed_under_the_right_key(tmp_path):
    from litproof.verify import ProofCache, cache_key, cache_meta

    lib = library()
    Verifier(lib, cache_dir=tmp_path).run()
    claim = lib["uses-a"]
    key, meta = cache_key(lib, claim), cache_meta(lib, claim, 24)
    path, cache = tmp_path / f"{key}.json", ProofCache(tmp_path)
    good = json.loads(path.read_text())
    assert cache.lookup(key, meta)[1] is None and cache.lookup("0" * 64, meta) == (None, None)  # no entry, no reason
    plants = {
        "another key": ({**good, "key": "f" * 64}, "records another key, ffffffffffff"),
        "another SymPy": ({**good, "meta": {**meta, "sympy": "0.1"}}, 'sympy is "0.1", this run\'s'),
        "other settings": ({**good, "meta": {**meta, "settings": {"samples": 3}}}, 'settings is {"samples": 3}'),
        "another fingerprint": ({**good, "meta": {**meta, "fingerprint": "0" * 64}}, "fingerprint is 0000000000000000"),
        "UNKNOWN": ({**good, "result": {**good["result"], "verdict": "UNKNOWN"}}, "records UNKNOWN, which is never"),
    }
    for what, (entry, reason) in plants.items():
        path.write_text(json.dumps(entry))
        hit, why = cache.lookup(key, meta)
        assert hit is None and why is not None and reason in why, (what, why)
    path.write_text("{not json")
    assert "cannot be read (JSONDecodeError" in (cache.lookup(key, meta)[1] or "")
