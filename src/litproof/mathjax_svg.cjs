// Render TeX to SVG with MathJax 4, one process per build.
// Usage: node mathjax_svg.cjs NODE_MODULES_DIR [SPEECH_LOCALE] [SPEECH_WORDS_JSON]
// Reads one JSON object per line, {"id": ..., "tex": ..., "display": true|false},
// and writes one per line back, {"id": ..., "svg": ..., "speech": ..., "glyphs": {...}}
// or {"id": ..., "error": ...}. The first line written is {"ready": true, "css": ...},
// the stylesheet MathJax's SVG output expects.
//
// Glyphs are shared (fontCache 'global'): an SVG only <use>s a glyph by id, and
// "glyphs" maps the ids first used by this formula to their <path> elements, which
// the caller puts once in each page that uses them. "speech" is the formula in
// words, from MathJax's own speech rule engine (clearspeak), for aria-label and search; it reads
// the notation of these notes through the speech rules below (SPEECH_WORDS_JSON gives their words).
// A request {"id": ..., "dot": ...} is a Graphviz graph instead: it is laid out by
// @viz-js/viz (Graphviz compiled to WebAssembly), loaded on the first such request.
const path = require('path');
const readline = require('readline');

// Drop what nothing reads (data-latex repeats the TeX on every node and was most of the weight),
// shorten glyph ids, and unwrap groups that carry no attribute. The picture is unchanged.
const unwrap = (svg) => {
  const out = [], keep = [];
  for (const tok of svg.split(/(<[^>]+>)/)) {
    if (tok === '<g>') { keep.push(false); continue; }
    if (tok.startsWith('<g ')) keep.push(true);
    if (tok === '</g>' && !keep.pop()) continue;
    out.push(tok);
  }
  return out.join('');
};
const slim = (svg) => {
  svg = svg.replace(/ data-(?:latex|mml-node|c|mjx-texclass)="[^"]*"/g, '')
    .replace(/ xmlns(?::xlink)?="[^"]*"| focusable="false"/g, '')
    .replace(/ xlink:href="#MJX-NCM-/g, ' href="#mj-')
    .replace(/<use ([^>]*)><\/use>/g, '<use $1/>')
    // colours and stroke come from the stylesheet (litproof.css), for every formula at once
    .replace(/<g stroke="currentColor" fill="currentColor" stroke-width="0" /g, '<g ')
    .replace(/ transform="translate\(([-\d.]+),0\)/g, ' transform="translate($1)')
    .replace(/scale\(0\.(\d+)\)/g, 'scale(.$1)')
    .replace(/ style="vertical-align: (-?)0?(\.\d+|\d+(?:\.\d+)?)ex;"/g, ' style="vertical-align:$1$2ex"')
    // overflow="scroll" is read only with display (MathJax's stylesheet): an inline formula drops it
    .replace(/^(<mjx-container [^>]*?) overflow="scroll">/, '$1>');
  svg = unwrap(svg);
  for (let before = ''; before !== svg;) {
    before = svg;
    svg = svg.replace(/<g transform="([^"]*)"><use ((?:(?!transform=)[^>])*)\/><\/g>/g, '<use $2 transform="$1"/>');
  }
  return svg;
};

// -- the speech rules ----------------------------------------------------------------------------
// The speech rule engine (SRE) guesses what juxtaposition and scripts mean: "f p" in a subscript
// is f applied to p, any superscript is a power, [a]_x is a bracket "sub times". These notes
// mean one thing by each, so the speech pass (and only it: the picture is drawn from the TeX as
// written) rewrites MathJax's internal MathML before SRE reads it, by these rules, in this order:
//  1. a subscript is a list of one-character indices: its parts are joined by INVISIBLE TIMES
//     (U+2062, MathML's own mark for juxtaposition), and a run of digits is split into digits,
//     so lambda_{fp} is "lambda sub f p" and e_{123} "e sub 1 2 3";
//  2. a superscript T is words.transpose (before a group or a matrix written out,
//     words.transpose_of), -T words.inverse_transpose, -1 on a bold symbol words.inverse; a mark (*, prime) on a symbol, and a letter on a symbol that is decorated
//     (an accent, bold) or has a subscript too, is a label: written as a script after an empty
//     base, which SRE reads "sub f and super e", not "to the e-th power" (k^k stays a power), and
//     so is a word (t^cv);
//  3. [a]_x is words.cross_matrix followed by a (in parentheses unless it is one symbol, p_21 too);
//  4. x between two numbers is a size: words.by ("3 by 3");
//  5. ( a | b | c ) is words.columns, the columns separated by commas;
//  6. after anything but a bare letter (the only thing these notes apply as a function, N(i_1, ...))
//     juxtaposition is a product: an INVISIBLE TIMES is put in, so F u is not "F of u".
// The dot and cross products are read "dot" and "cross" by SRE's own clearspeak preferences
// (STYLE). A rule whose words are not given is left out. tests/test_mathjax.py holds twenty
// formulas of the paper against the words they must be read as.
const STYLE = 'MultsymbolDot_Dot:MultsymbolX_Cross';
// SRE's words that are not the language's spelling, by locale, replaced whole-word in what it says (the
// only change made to its output): U+03BB is LAMDA in Unicode's names, and SRE's English reads it so.
const SPELLING = {en: {lamda: 'lambda'}};
const respell = (speech, locale) => speech.replace(/\p{L}+/gu, (w) => (SPELLING[locale] || {})[w] || w);
const INVISIBLE_TIMES = '\u2062';
const speechRules = (words) => ({data}) => {
  // nodes are made by MathJax's MathML factory, under the TeX parser's (whose extensions expect a parse under way)
  const mml = data.nodeFactory.mmlFactory;
  const token = (kind, text) => { const t = mml.create(kind); t.appendChild(mml.create('text').setText(text)); return t; };
  const node = (kind, list) => { const n = mml.create(kind); for (const k of list) n.appendChild(k); return n; };
  const mo = (text) => token('mo', text);
  const mtext = (text) => token('mtext', text);
  const row = (list) => node('mrow', list);
  // a word after what it applies to, as a postfix operator (as text, SRE joins it with "times")
  const postfix = (text) => { const t = token('mo', text); t.attributes.set('form', 'postfix'); return t; };
  const kids = (n) => (n.childNodes || []).filter((c) => c && c.kind !== 'text');
  const setKids = (n, list) => { n.childNodes = []; for (const k of list) n.appendChild(k); };
  const isRow = (n) => n.isInferred || n.isKind('mrow');
  // what a group stands for: through TeXAtoms and rows of one
  const core = (n) => {
    while (n && (n.isKind('TeXAtom') || isRow(n)) && kids(n).length === 1) n = kids(n)[0];
    return n;
  };
  const text = (n) => { const c = core(n); return c && c.isToken ? c.getText() : null; };
  const bold = (n) => { const c = core(n); return !!c && c.isToken && /bold/.test(c.attributes.get('mathvariant') || ''); };
  const decorated = (n) => { const c = core(n); return bold(n) || is(c, 'mover', 'munder'); };
  const symbol = (n) => {  // a letter, bold or not, possibly under an accent
    let c = core(n);
    if (c && (c.isKind('mover') || c.isKind('munder'))) c = core(kids(c)[0]);
    return !!c && c.isKind('mi');
  };
  // the kind itself: isKind() is instanceof, and msub and msup are kinds of msubsup
  const is = (n, ...names) => !!n && names.includes(n.kind);
  const walk = (n, visit) => { for (const k of kids(n)) walk(k, visit); visit(n); };
  const replace = (old, now) => old.parent.replaceChild(now, old);
  const joined = (list) => list.flatMap((k, i) => (i ? [mo(INVISIBLE_TIMES), k] : [k]));
  // 1. index lists
  walk(data.root, (n) => {
    if (!is(n, 'msub', 'msubsup') || !kids(n)[1]) return;
    const sub = kids(n)[1];
    const inner = core(sub);
    if (inner && inner.isKind('mn') && /^\d{2,}$/.test(inner.getText())) {
      replace(inner, row(joined([...inner.getText()].map((d) => token('mn', d)))));
      return;
    }
    let list = sub;
    while (list && !isRow(list) && kids(list).length === 1) list = kids(list)[0];
    if (list && isRow(list) && kids(list).length > 1 && !kids(list).some((k) => k.isEmbellished)) {
      setKids(list, joined(kids(list)));
    }
  });
  // a superscript that names, not raises: a mark on a symbol; a letter on a decorated symbol, or with a
  // subscript beside it; a word (cv, px) on a symbol
  const label = (n, base, c) => symbol(base) && !!c && c.isToken && (
    /^[*\u2217\u2032]$/.test(c.getText())
    || (c.isKind('mi') && c.getText().length === 1 && (decorated(base) || is(n, 'msubsup')))
    || (c.isKind('mi') && /^\p{L}{2,}$/u.test(c.getText())));
  // 2. superscripts that are not powers
  walk(data.root, (n) => {
    const sup = is(n, 'msubsup') ? kids(n)[2] : is(n, 'msup') ? kids(n)[1] : null;
    if (!sup) return;
    const base = kids(n)[0];
    const c = core(sup);
    const parts = c && isRow(c) ? kids(c) : [];
    const minus = parts.length === 2 && text(parts[0]) === '\u2212';
    const said = text(sup) === 'T' ? words.transpose
      : minus && text(parts[1]) === 'T' ? words.inverse_transpose
      : minus && text(parts[1]) === '1' && bold(base) ? words.inverse : null;
    const kept = is(n, 'msubsup') ? node('msub', [base, kids(n)[1]]) : base;  // the subscript stays
    if (said === words.transpose && words.transpose_of && !symbol(base)) {
      replace(n, row([mtext(words.transpose_of), kept]));  // a group: SRE would say "times" before a word after it
    } else if (said) {
      // an INVISIBLE TIMES first: without it SRE reads F^T, G^T as the function F applied to the word
      replace(n, row([kept, mo(INVISIBLE_TIMES), postfix(said)]));
    } else if (label(n, base, c)) {
      const script = is(n, 'msubsup') ? node('msubsup', [row([]), kids(n)[1], sup]) : node('msup', [row([]), sup]);
      replace(n, row([base, script]));
    }
  });
  // 3. the cross-product matrix
  const crossMatrices = new Set();
  if (words.cross_matrix) walk(data.root, (n) => {
    if (!is(n, 'msub')) return;
    const [base, sub] = kids(n);
    const parts = base && isRow(base) ? kids(base) : [];
    if (text(sub) !== '\u00D7' || parts.length < 3 || text(parts[0]) !== '[' || text(parts[parts.length - 1]) !== ']') return;
    const inner = parts.slice(1, -1);
    const one = inner.length === 1 && (symbol(inner[0]) || (is(core(inner[0]), 'msub') && symbol(kids(core(inner[0]))[0])));
    const arg = one ? inner : [mo('('), ...inner, mo(')')];
    const now = row([mtext(words.cross_matrix), ...arg]);
    crossMatrices.add(now);
    replace(n, now);
  });
  // 4. sizes; 5. columns
  walk(data.root, (n) => {
    if (!isRow(n)) return;
    const list = kids(n);
    if (words.by) list.forEach((k, i) => {
      if (text(k) === '\u00D7' && list[i - 1] && list[i + 1] && list[i - 1].isKind('mn') && list[i + 1].isKind('mn')) n.replaceChild(mtext(words.by), k);
    });
    const bars = list.filter((k) => text(k) === '\u2223');
    if (words.columns && bars.length && text(list[0]) === '(' && text(list[list.length - 1]) === ')') {
      setKids(n, [mtext(words.columns), ...list.slice(1, -1).map((k) => (text(k) === '\u2223' ? mo(',') : k))]);
    }
  });
  // 6. products
  walk(data.root, (n) => {
    if (!isRow(n)) return;
    const list = kids(n);
    const out = [];
    list.forEach((k, i) => {
      const prev = list[i - 1];
      const bare = prev && core(prev) && core(prev).isKind('mi') && !bold(prev);
      if (prev && !prev.isEmbellished && !k.isEmbellished && !bare && !prev.isKind('mspace') && !k.isKind('mspace')
          && !prev.isKind('mtext') && !k.isKind('mtext') && !(core(prev) && core(prev).isKind('mo'))) {
        out.push(crossMatrices.has(prev) && words.times ? mtext(words.times) : mo(INVISIBLE_TIMES));
      }
      out.push(k);
    });
    if (out.length !== list.length) setKids(n, out);
  });
};

const modules = process.argv[2] || 'node_modules';
const locale = process.argv[3] || 'en';
const words = JSON.parse(process.argv[4] || '{}');
const mathjax = require(path.resolve(modules, 'mathjax', 'node-main.cjs'));

mathjax.init({
  loader: {load: ['input/tex', 'output/svg', 'a11y/speech']},
  tex: {
    packages: {'[-]': ['noundefined']},
    formatError: (jax, err) => { throw err; },
  },
  svg: {fontCache: 'global', displayOverflow: 'scroll'},
  // Enrichment and speech are switched on only for the speech pass (see spoken below).
  options: {enableEnrichment: false, enableSpeech: false, enableBraille: false, sre: {locale, domain: 'clearspeak', style: STYLE}},
}).then((MathJax) => {
  const adaptor = MathJax.startup.adaptor;
  const doc = MathJax.startup.document;
  const cache = MathJax.startup.output.fontCache;
  const sent = new Set();
  let speaking = false;
  const rules = speechRules(words);
  MathJax.startup.input[0].postFilters.add((args) => { if (speaking) rules(args); }, 10);
  const rl = readline.createInterface({input: process.stdin, terminal: false});
  // Requests are answered strictly in order: each waits for the one before it.
  let queue = Promise.resolve();
  // The formula in words, through the speech rules. The equation number (\\tag, \\tag*) is left out:
  // the renderer knows it and ends the name with it (litproof.mathjax).
  const spoken = async (tex, display, steer = true) => {
    doc.options.enableEnrichment = doc.options.enableSpeech = true;
    speaking = steer;
    try {
      const node = await MathJax.tex2svgPromise(tex.replace(/\\tag\*?\{[^{}]*\}/g, ''), {display});
      return respell((adaptor.getAttribute(node, 'data-semantic-speech-none') || '').replace(/\s+/g, ' ').trim(), locale);
    } finally {
      doc.options.enableEnrichment = doc.options.enableSpeech = speaking = false;
    }
  };
  const newGlyphs = () => {
    const out = {};
    for (const glyph of adaptor.childNodes(cache.defs)) {
      const id = adaptor.getAttribute(glyph, 'id');
      if (id && !sent.has(id)) {
        sent.add(id);
        out[id.replace(/^MJX-NCM-/, 'mj-')] = adaptor.outerHTML(glyph).replace(/ id="MJX-NCM-/, ' id="mj-');
      }
    }
    return out;
  };
  let viz = null;
  const layout = async (request) => {
    try {
      viz = viz || await require(path.resolve(modules, '@viz-js', 'viz')).instance();
      const out = viz.render(request.dot, {format: 'svg'});
      return out.status === 'success'
        ? {id: request.id, svg: out.output}
        : {id: request.id, error: out.errors.map((e) => e.message).join('; ') || 'Graphviz failed'};
    } catch (e) {
      return {id: request.id, error: String(e.message || e)};
    }
  };
  const render = async (request) => {
    try {
      const node = await MathJax.tex2svgPromise(request.tex, {display: !!request.display});
      const raw = adaptor.outerHTML(node);
      const svg = slim(raw);
      return raw.includes('data-mjx-error') || raw.includes('merror')
        ? {id: request.id, error: 'MathJax reported an error in the output'}
        : {id: request.id, svg, speech: await spoken(request.tex, !!request.display), glyphs: newGlyphs()};
    } catch (e) {
      return {id: request.id, error: String(e.message || e)};
    }
  };
  rl.on('line', (line) => {
    if (!line.trim()) return;
    let request;
    try {
      request = JSON.parse(line);
    } catch (e) {
      process.stdout.write(JSON.stringify({id: null, error: 'bad request: ' + e.message}) + '\n');
      return;
    }
    queue = queue.then(() => ('dot' in request ? layout(request) : render(request))).then((reply) => {
      process.stdout.write(JSON.stringify(reply) + '\n');
    });
  });
  // The speech engine runs in a worker thread, which would keep node alive: leave when the input ends.
  rl.on('close', () => queue.then(() => process.exit(0)));
  // A canary: a process in which the rules do not change what SRE says (seen once in a loaded build, every
  // formula of the process read without them) reports it, and the caller starts another.
  const canary = '\\lambda_{fp}';
  queue = queue.then(async () => {
    const steered = (await spoken(canary, true)) !== (await spoken(canary, true, false));
    process.stdout.write(JSON.stringify({ready: true, steered, css: adaptor.textContent(MathJax.svgStylesheet())}) + '\n');
  });
}).catch((e) => {
  process.stderr.write('MathJax failed to start: ' + (e.stack || e) + '\n');
  process.exit(2);
});
