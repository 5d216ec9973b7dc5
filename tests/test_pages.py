"""Page-level finishing: unique ids, names that wrap between words, alt text in words, claims in search."""

from __future__ import annotations

import json
from types import SimpleNamespace

from litproof.pages import (
    add_search_entries,
    break_names_at_underscores,
    claim_entries,
    figure_alt_in_words,
    unique_code_ids,
    unique_heading_ids,
)

WORDS = "bold e bar sub 2 equals bold p sub 21"
FORMULA = (
    f'<mjx-container role="img" aria-label="{WORDS}" class="MathJax"><svg></svg>'
    f'<span class="lp-speech" hidden>{WORDS}</span></mjx-container>'
)


def test_a_heading_that_shares_a_claims_id_is_renamed_in_page_and_toc():
    page = (
        '<h2 id="one-equation-remains">One equation remains'
        '<a class="headerlink" href="#one-equation-remains">&para;</a></h2>'
        '<div class="lp-item" id="one-equation-remains">...</div>'
        '<h2 id="other">Other<a class="headerlink" href="#other">&para;</a></h2>'
    )
    toc = [SimpleNamespace(id="one-equation-remains", children=[SimpleNamespace(id="other", children=[])])]
    out = unique_heading_ids(page, toc)
    assert '<h2 id="one-equation-remains_1">' in out and 'href="#one-equation-remains_1"' in out
    assert '<div class="lp-item" id="one-equation-remains">' in out and '<h2 id="other">' in out
    assert toc[0].id == "one-equation-remains_1" and toc[0].children[0].id == "other"


def test_every_code_block_gets_its_own_id():
    out = unique_code_ids(
        '<div id="eq-5"><pre><code>a</code></pre><pre class="x"><code>b</code></pre><pre id="kept"></pre></div>'
    )
    assert out.count('id="lp-code-') == 2 and 'id="kept"' in out


def test_code_names_wrap_only_after_underscores():
    out = break_names_at_underscores(
        '<code class="lp-name">u_eq_g</code> <code>build/report.json</code> <pre><code>x_1 = 2</code></pre>'
    )
    assert '<code class="lp-name">u_<wbr>eq_<wbr>g</code>' in out
    assert "<code>build/report.json</code>" in out and "<code>x_1 = 2</code>" in out


def test_figure_alt_text_reads_formulas_as_words():
    page = (
        '<figure class="lp-figure" id="fig-2"><img src="f.svg" alt="The epipole $\\bar e_2$">'
        f"<figcaption>The epipole {FORMULA}.</figcaption></figure>"
    )
    out = figure_alt_in_words(page)
    assert f'alt="The epipole {WORDS} {WORDS}."' not in out
    assert 'alt="The epipole bold e bar sub 2 equals bold p sub 21."' in out


def test_claims_get_search_entries_with_number_name_sentence_and_words():
    page = (
        "<h2 id='epipoles'>Epipoles</h2>"
        "<p>Each camera sees the other's centre at a point called the <em>epipole</em>. More.</p>"
        f'<div class="lp-item" id="epipole-2-eq-p21"><div class="lp-head">x</div><div class="lp-math">{FORMULA}</div>'
        "<details><p>Decided exactly.</p></details></div><p>Later prose.</p>"
    )
    [entry] = claim_entries(page, "epipolar/", {"epipole-2-eq-p21": ("epipole-2-eq-p21", "(13a)", "epipole_2_eq_p21")})
    assert entry["location"] == "epipolar/#epipole-2-eq-p21"
    assert entry["title"] == "(13a) epipole-2-eq-p21 epipole 2 eq p21"
    assert entry["text"].startswith("Each camera sees the other's centre at a point called the epipole.")
    assert (
        "Epipoles" in entry["text"]
        and "bold e bar sub 2 equals bold p sub 21" in entry["text"]
        and "Decided" not in entry["text"]
    )


def test_search_entries_replace_their_own_locations_only(tmp_path):
    index = tmp_path / "search_index.json"
    index.write_text(
        json.dumps(
            {
                "config": {},
                "docs": [
                    {"location": "a/#x", "title": "old", "text": ""},
                    {"location": "a/", "title": "A", "text": ""},
                ],
            }
        )
    )
    add_search_entries(index, [{"location": "a/#x", "title": "new", "text": "t"}])
    docs = json.loads(index.read_text())["docs"]
    assert [d["title"] for d in docs] == ["A", "new"]
