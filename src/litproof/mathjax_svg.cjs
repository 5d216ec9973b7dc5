// Render TeX to SVG with MathJax 4, one process per build.
// Usage: node mathjax_svg.cjs NODE_MODULES_DIR
// Reads one JSON object per line, {"id": ..., "tex": ..., "display": true|false},
// and writes one per line back, {"id": ..., "svg": ...} or {"id": ..., "error": ...}.
// A request {"id": ..., "dot": ...} is a Graphviz graph instead: it is laid out by
// @viz-js/viz (Graphviz compiled to WebAssembly), loaded on the first such request.
const path = require('path');
const readline = require('readline');

const modules = process.argv[2] || 'node_modules';
const mathjax = require(path.resolve(modules, 'mathjax', 'node-main.cjs'));

mathjax.init({
  loader: {load: ['input/tex', 'output/svg']},
  tex: {
    packages: {'[-]': ['noundefined']},
    formatError: (jax, err) => { throw err; },
  },
  svg: {fontCache: 'local'},
}).then((MathJax) => {
  const adaptor = MathJax.startup.adaptor;
  const rl = readline.createInterface({input: process.stdin, terminal: false});
  // Requests are answered strictly in order: each waits for the one before it.
  let queue = Promise.resolve();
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
      const svg = adaptor.outerHTML(node);
      return svg.includes('data-mjx-error') || svg.includes('merror')
        ? {id: request.id, error: 'MathJax reported an error in the output'}
        : {id: request.id, svg};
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
  process.stdout.write(JSON.stringify({ready: true}) + '\n');
}).catch((e) => {
  process.stderr.write('MathJax failed to start: ' + (e.stack || e) + '\n');
  process.exit(2);
});
