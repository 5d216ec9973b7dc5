// Render TeX to SVG with MathJax 4, one process per build.
// Usage: node mathjax_svg.cjs NODE_MODULES_DIR [SPEECH_LOCALE]
// Reads one JSON object per line, {"id": ..., "tex": ..., "display": true|false},
// and writes one per line back, {"id": ..., "svg": ..., "speech": ..., "glyphs": {...}}
// or {"id": ..., "error": ...}. The first line written is {"ready": true, "css": ...},
// the stylesheet MathJax's SVG output expects.
//
// Glyphs are shared (fontCache 'global'): an SVG only <use>s a glyph by id, and
// "glyphs" maps the ids first used by this formula to their <path> elements, which
// the caller puts once in each page that uses them. "speech" is the formula in
// words, from MathJax's own speech rule engine (clearspeak), for aria-label and search.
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
    .replace(/ style="vertical-align: (-?)0?(\.\d+|\d+(?:\.\d+)?)ex;"/g, ' style="vertical-align:$1$2ex"');
  svg = unwrap(svg);
  for (let before = ''; before !== svg;) {
    before = svg;
    svg = svg.replace(/<g transform="([^"]*)"><use ((?:(?!transform=)[^>])*)\/><\/g>/g, '<use $2 transform="$1"/>');
  }
  return svg;
};

const modules = process.argv[2] || 'node_modules';
const locale = process.argv[3] || 'en';
const mathjax = require(path.resolve(modules, 'mathjax', 'node-main.cjs'));

mathjax.init({
  loader: {load: ['input/tex', 'output/svg', 'a11y/speech']},
  tex: {
    packages: {'[-]': ['noundefined']},
    formatError: (jax, err) => { throw err; },
  },
  svg: {fontCache: 'global', displayOverflow: 'scroll'},
  // Enrichment and speech are switched on only for the speech pass (see spoken below).
  options: {enableEnrichment: false, enableSpeech: false, enableBraille: false, sre: {locale, domain: 'clearspeak'}},
}).then((MathJax) => {
  const adaptor = MathJax.startup.adaptor;
  const doc = MathJax.startup.document;
  const cache = MathJax.startup.output.fontCache;
  const sent = new Set();
  const rl = readline.createInterface({input: process.stdin, terminal: false});
  // Requests are answered strictly in order: each waits for the one before it.
  let queue = Promise.resolve();
  // The formula in words. The equation number is left out: the block shows it as text.
  const spoken = async (tex, display) => {
    doc.options.enableEnrichment = doc.options.enableSpeech = true;
    try {
      const node = await MathJax.tex2svgPromise(tex.replace(/\\tag\{[^{}]*\}/g, ''), {display});
      return (adaptor.getAttribute(node, 'data-semantic-speech-none') || '').replace(/\s+/g, ' ').trim();
    } finally {
      doc.options.enableEnrichment = doc.options.enableSpeech = false;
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
  process.stdout.write(JSON.stringify({ready: true, css: adaptor.textContent(MathJax.svgStylesheet())}) + '\n');
}).catch((e) => {
  process.stderr.write('MathJax failed to start: ' + (e.stack || e) + '\n');
  process.exit(2);
});
