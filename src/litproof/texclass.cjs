// Ask MathJax 4's TeX input which atoms of a formula are relations (TeX's class REL).
// Usage: node texclass.cjs NODE_MODULES_DIR
// Reads one JSON object per line and writes one per line back, in order:
//   {"id": ..., "tex": "a \\le b"}  ->  {"id": ..., "rel": [["\\le", "≤"], ...], "words": [...]}  or  {"id": ..., "error": ...}
//   {"id": ..., "chars": "=:→a"}    ->  {"id": ..., "rel": "=:→"}
// A formula's relations are its nodes whose texClass is REL, after MathJax's own parse: the
// macro tables of every TeX package it loads and its operator dictionary decide, not a list
// kept here. Each is reported as the TeX that made it (its data-latex) and its text. Text
// inside the formula (\text, \unicode) is also read character by character: a character of
// it is reported, as ["", c], when that character alone, as math, would be a relation.
// "words" lists, as [tex, text], each text node (mtext, from \text, \mbox, \hbox, \textrm, ...) that
// holds a letter: words set inside a formula, which the docs rule keeps out of inline math.
// The first line written is {"ready": true, "version": ...}, MathJax's version.
const path = require('path');
const readline = require('readline');

const modules = process.argv[2] || 'node_modules';
const mathjax = require(path.resolve(modules, 'mathjax', 'node-main.cjs'));

mathjax.init({
  loader: {load: ['input/tex']},
  tex: {packages: {'[-]': ['noundefined']}, formatError: (jax, err) => { throw err; }},
}).then((MathJax) => {
  const REL = MathJax._.core.MmlTree.MmlNode.TEXCLASS.REL;
  const COMPILED = MathJax._.core.MathItem.STATE.COMPILED;
  const doc = MathJax.startup.document;
  const parse = (tex) => doc.convertPromise(tex, {display: false, end: COMPILED});
  const isRelation = new Map();  // one character, as math: a relation?
  const charIsRelation = async (c) => {
    if (!isRelation.has(c)) {
      const hex = c.codePointAt(0).toString(16).toUpperCase();
      let rel = false;
      try {
        rel = walk(await parse(`\\char"${hex}`), [], []).length > 0;
      } catch (e) {
        rel = false;  // a character MathJax cannot set is not a relation sign
      }
      isRelation.set(c, rel);
    }
    return isRelation.get(c);
  };
  // An accent (\vec's arrow, \overrightarrow's) is set as an mo over its base, with the class its
  // character has as an operator; TeX sets it as \mathaccent, which is no relation.
  const isAccent = (node) => {
    const parent = node.parent;
    return node.kind === 'mo' && !!parent && ['mover', 'munder', 'munderover'].includes(parent.kind) &&
      parent.childNodes.indexOf(node) > 0 && node.attributes.get('accent') === true;
  };
  const walk = (node, out, texts) => {
    if (node.texClass === REL && !isAccent(node)) {
      out.push([node.attributes.get('data-latex') || '', node.isToken ? node.getText() : '']);
    } else if (node.kind === 'mtext') {
      texts.push([node.attributes.get('data-latex') || '', node.getText()]);
    }
    for (const child of node.childNodes || []) if (child && typeof child === 'object') walk(child, out, texts);
    return out;
  };
  const relations = async (tex) => {
    const texts = [];
    const out = walk(await parse(tex), [], texts);
    for (const [, text] of texts) {
      for (const c of text) if (await charIsRelation(c)) out.push(['', c]);
    }
    return {rel: out, words: texts.filter(([, text]) => /\p{L}/u.test(text))};
  };
  const answer = async (request) => {
    try {
      if ('chars' in request) {
        const rel = [];
        for (const c of request.chars) if (await charIsRelation(c)) rel.push(c);
        return {id: request.id, rel: rel.join('')};
      }
      return {id: request.id, ...(await relations(request.tex))};
    } catch (e) {
      return {id: request.id, error: String(e.message || e)};
    }
  };
  const rl = readline.createInterface({input: process.stdin, terminal: false});
  let queue = Promise.resolve();
  rl.on('line', (line) => {
    if (!line.trim()) return;
    const request = JSON.parse(line);
    queue = queue.then(() => answer(request)).then((reply) => process.stdout.write(JSON.stringify(reply) + '\n'));
  });
  rl.on('close', () => queue.then(() => process.exit(0)));
  process.stdout.write(JSON.stringify({ready: true, version: MathJax.version}) + '\n');
}).catch((e) => {
  process.stderr.write('MathJax failed to start: ' + (e.stack || e) + '\n');
  process.exit(2);
});
