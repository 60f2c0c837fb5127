// @ts-check
// `dist/hypercam.html`: the whole app in ONE file, for a lecture laptop without a network or a
// deck folder on a USB stick. Opened from file:// it needs no server and makes no request:
//
//   the wasm        each module (the app's, the picture and exercise modules') gzip -9 (see compressWasm),
//                   base64, in a data block (<script type="application/octet-stream">),
//                   decompressed in the page with DecompressionStream when its glue's init()
//                   is called, and handed to wasm-bindgen's init({ module_or_path: bytes })
//   the JS          app/main.js and the local modules it imports (site/app/, the glue),
//                   bundled by bundle() below into one inline <script type="module">
//   the CSS         style.css in an inline <style>
//   favicon.svg, fallback.png   data: URLs
//   the CSP         index.html's, with the inline script's and style's sha256 hashes in place
//                   of 'self' (file:// has no origin worth trusting) and default-src 'none'
//
//   node scripts/single-file.mjs [--dist=DIR]      (npm run build calls singleFile() at its end)
//
// bundle() is a small, strict bundler for exactly the module syntax of these files: each local
// module runs in a function scope of its own that returns its exports, in dependency order,
// and an importer's `import def, { a, b as c } from './x.js'` becomes a destructuring of that
// object; import.meta.url is the URL the module would have had as a file next to the page. A
// dynamic `import('./x.js')` (one string literal) bundles x.js as a static import would and
// becomes a resolved Promise of its exports: x.js runs at the start with the others, which is
// right for what the page imports so (the picture module's glue, whose top level only
// defines: its init() is what loads a wasm). What
// it does not understand (import() of an expression, `import * as`, a re-export, an import of a
// package or URL, a cycle, import.meta other than .url) throws, naming the file and line. Exports are the
// values a module has when it has run (a later assignment to an exported `let` is not seen
// by its importers; these files export functions, classes and constants).
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';

const HERE = dirname(fileURLToPath(import.meta.url));
const DEFAULT_DIST = join(HERE, '..', 'dist');
export const SINGLE_FILE = 'hypercam.html';
/**
 * The wasm modules, the app first, then the picture module the page loads on first use, the
 * exercise module it loads with the first exercise (decision 84) and the conventions module it
 * loads when the conventions view first shows code (decision 87): the
 * crate, its wasm-bindgen name, its glue and its wasm in the site, and the id of its data block
 * in the single file. The build (build.mjs) builds these and this bundler inlines them.
 */
export const WASMS = [
  { crate: 'hypercam-web', name: 'hypercam_web', block: 'hypercam-wasm' },
  { crate: 'hypercam-picture', name: 'hypercam_picture', block: 'hypercam-picture-wasm' },
  { crate: 'hypercam-exercise', name: 'hypercam_exercise', block: 'hypercam-exercise-wasm' },
  { crate: 'hypercam-conventions', name: 'hypercam_conventions', block: 'hypercam-conventions-wasm' },
].map((w) => ({ ...w, glue: `pkg/${w.name}.js`, wasm: `pkg/${w.name}_bg.wasm` }));
const GLUE = WASMS[0].glue;
/** The page's module, from the folder's root (site/index.html's script). */
const ENTRY = 'app/main.js';

// --- The tokenizer: enough of JavaScript's lexical grammar to find the module statements ---

/**
 * @typedef {{ type: 'name' | 'punct' | 'string' | 'template' | 'regex' | 'number', value: string,
 *   start: number, end: number, line: number, nl: boolean }} Token
 * `nl`: a line break between the previous token and this one.
 */

/** Names after which a `/` starts a regular expression (not a division). */
const REGEX_AFTER = new Set(['return', 'typeof', 'instanceof', 'in', 'of', 'new', 'delete', 'void', 'throw', 'case',
  'do', 'else', 'yield', 'await', 'export', 'default', 'extends']);

export class BundleError extends Error {}

/**
 * @param {string} src
 * @param {string} file  for error messages
 * @returns {Token[]}
 */
export function tokenize(src, file = '<input>') {
  /** @type {Token[]} */
  const tokens = [];
  let i = 0;
  let line = 1;
  let nl = false;
  /** '{' for a brace, '${' for a template's substitution (its '}' resumes the template). */
  const braces = [];
  const fail = (msg, at = line) => {
    throw new BundleError(`${file}:${at}: ${msg}`);
  };
  const push = (type, start, startLine) => {
    tokens.push({ type, value: src.slice(start, i), start, end: i, line: startLine, nl });
    nl = false;
  };
  const countLines = (from, to) => {
    for (let k = from; k < to; k++) if (src.charCodeAt(k) === 10) line++;
  };
  /** Scans a template's text from i (after ` or }) to its end or its next ${. */
  const templateChunk = (start, startLine) => {
    for (;;) {
      if (i >= src.length) fail('unterminated template literal', startLine);
      const c = src[i];
      if (c === '\\') i += 2;
      else if (c === '`') {
        i++;
        break;
      } else if (c === '$' && src[i + 1] === '{') {
        i += 2;
        braces.push('${');
        break;
      } else i++;
    }
    countLines(start, i);
    push('template', start, startLine);
  };
  const regexAllowed = () => {
    const prev = tokens[tokens.length - 1];
    if (!prev) return true;
    if (prev.type === 'name') return REGEX_AFTER.has(prev.value);
    // After ) and ] a division; after } (mostly a block's end) a regular expression.
    if (prev.type === 'punct') return !(prev.value === ')' || prev.value === ']');
    return false;
  };
  if (src.startsWith('#!')) while (i < src.length && src[i] !== '\n') i++;
  while (i < src.length) {
    const c = src[i];
    const start = i;
    const startLine = line;
    if (c === '\n') {
      line++;
      nl = true;
      i++;
    } else if (c === ' ' || c === '\t' || c === '\r' || c === '\f' || c === '\v' || c === '\u00a0' || c === '\ufeff' || c === '\u2028' || c === '\u2029') {
      i++;
    } else if (c === '/' && src[i + 1] === '/') {
      while (i < src.length && src[i] !== '\n') i++;
    } else if (c === '/' && src[i + 1] === '*') {
      const endAt = src.indexOf('*/', i + 2);
      if (endAt < 0) fail('unterminated comment');
      i = endAt + 2;
      const before = line;
      countLines(start, i);
      if (line !== before) nl = true;
    } else if (c === '"' || c === "'") {
      i++;
      while (i < src.length && src[i] !== c) {
        if (src[i] === '\\') i++;
        else if (src[i] === '\n') fail('unterminated string');
        i++;
      }
      if (i >= src.length) fail('unterminated string');
      i++;
      countLines(start, i); // line continuations
      push('string', start, startLine);
    } else if (c === '`') {
      i++;
      templateChunk(start, startLine);
    } else if (c === '}' && braces[braces.length - 1] === '${') {
      braces.pop();
      i++;
      templateChunk(start, startLine);
    } else if (c === '/' && regexAllowed()) {
      i++;
      let inClass = false;
      for (;;) {
        if (i >= src.length || src[i] === '\n') fail('unterminated regular expression');
        const r = src[i];
        if (r === '\\') i++;
        else if (r === '[') inClass = true;
        else if (r === ']') inClass = false;
        else if (r === '/' && !inClass) break;
        i++;
      }
      i++;
      while (i < src.length && /[\w$]/.test(src[i])) i++; // flags
      push('regex', start, startLine);
    } else if (/[0-9]/.test(c) || (c === '.' && /[0-9]/.test(src[i + 1] || ''))) {
      i++;
      while (i < src.length && /[\w.]/.test(src[i])) i++;
      push('number', start, startLine);
    } else if (/[\p{ID_Start}$_\\]/u.test(c) || (c >= '\ud800' && c <= '\udbff')) {
      const m = /^[\p{ID_Start}$_\\][\p{ID_Continue}$\u200c\u200d\\]*/u.exec(src.slice(i, i + 256));
      i += m ? m[0].length : 1;
      push('name', start, startLine);
    } else {
      if (c === '{') braces.push('{');
      else if (c === '}') {
        if (braces.pop() === undefined) fail('unbalanced }');
      }
      i++;
      push('punct', start, startLine);
    }
  }
  if (braces.length) fail('unbalanced { or ${ at the end of the file');
  return tokens;
}

// --- Module statements ----------------------------------------------------------------------

/**
 * @typedef {{ start: number, end: number, line: number, spec: string,
 *   bindings: { imported: string, local: string }[] }} ImportStatement
 * @typedef {{ start: number, end: number, line: number, spec: string }} DynamicImport
 * @typedef {{ imports: ImportStatement[], dynamic: DynamicImport[], exports: Map<string, string>,
 *   edits: { start: number, end: number, text: string }[], metaUrl?: boolean }} ModuleInfo
 * exports: exported name → local name; dynamic: its `import('./x.js')` expressions (their text
 * from start to end); metaUrl: it uses import.meta.url.
 */

/** What import.meta.url becomes: the module's URL had it stayed a file next to the page. */
const META_URL = '__hypercam_meta_url';

const STATEMENT_START = new Set(['export', 'import', 'const', 'let', 'var', 'function', 'class', 'async', 'if', 'for',
  'while', 'do', 'return', 'switch', 'try', 'throw']);

/**
 * The import and export statements of a module's source, and the edits that take them out.
 * @param {string} src
 * @param {string} file
 * @returns {ModuleInfo}
 */
export function parseModule(src, file = '<input>') {
  const t = tokenize(src, file);
  /** @type {ModuleInfo} */
  const info = { imports: [], dynamic: [], exports: new Map(), edits: [] };
  const fail = (tok, msg) => {
    throw new BundleError(`${file}:${tok ? tok.line : '?'}: ${msg}`);
  };
  const is = (k, value, type = undefined) => !!t[k] && t[k].value === value && (type === undefined || t[k].type === type);
  const name = (k, what) => {
    if (!t[k] || t[k].type !== 'name') fail(t[k] || t[k - 1], `expected ${what}, found ${t[k] ? t[k].value : 'the end of the file'}`);
    return t[k].value;
  };
  const addExport = (tok, exported, local) => {
    if (info.exports.has(exported)) fail(tok, `duplicate export ${exported}`);
    info.exports.set(exported, local);
  };
  /** Strips `export` (and `default`) tokens k..k+n-1, keeping the text's line breaks. */
  const strip = (from, to, text = '') => info.edits.push({ start: t[from].start, end: t[to].end, text });
  /** `{ a, b as c }` from token k (the '{'): [{ name, alias }], and the index after '}'. */
  const braceList = (k) => {
    const list = [];
    k++;
    while (!is(k, '}', 'punct')) {
      if (t[k] && t[k].type === 'string') fail(t[k], `a string name in { } is not supported: ${t[k].value}`);
      const a = name(k, 'a name in { }');
      let alias = a;
      k++;
      if (is(k, 'as', 'name')) {
        alias = name(k + 1, `a name after "${a} as"`);
        k += 2;
      }
      list.push({ name: a, alias });
      if (is(k, ',', 'punct')) k++;
      else if (!is(k, '}', 'punct')) fail(t[k] || t[k - 1], 'expected , or } in the list');
    }
    return { list, next: k + 1 };
  };
  /** The end (token index, inclusive) of a statement that ends at token k, with an optional ';'. */
  const semi = (k) => (is(k + 1, ';', 'punct') ? k + 1 : k);

  let depth = 0;
  for (let k = 0; k < t.length; k++) {
    const tok = t[k];
    if (tok.type === 'punct') {
      if ('([{'.includes(tok.value)) depth++;
      else if (')]}'.includes(tok.value)) depth--;
      continue;
    }
    if (tok.type === 'template') {
      // `${` opens a substitution, a chunk starting with `}` closes one.
      if (tok.value.startsWith('}')) depth--;
      if (tok.value.endsWith('${')) depth++;
      continue;
    }
    if (tok.type !== 'name' || (tok.value !== 'import' && tok.value !== 'export')) continue;
    const prev = t[k - 1];
    if (prev && prev.type === 'punct' && (prev.value === '.' || prev.value === '?.')) continue; // x.import
    if (is(k + 1, ':', 'punct')) continue; // { import: ... }
    if (tok.value === 'import') {
      if (is(k + 1, '(', 'punct')) {
        // import('./x.js'): bundled as a static import is, the expression its exports' Promise.
        if (!(t[k + 2] && t[k + 2].type === 'string' && is(k + 3, ')', 'punct'))) fail(tok, 'a dynamic import() of anything but one string literal is not supported');
        info.dynamic.push({ start: tok.start, end: t[k + 3].end, line: tok.line, spec: stringValue(t[k + 2].value) });
        k += 3;
        continue;
      }
      if (is(k + 1, '.', 'punct')) {
        // import.meta.url: the module's own URL (where it was in the folder), see bundle().
        if (!(is(k + 2, 'meta', 'name') && is(k + 3, '.', 'punct') && is(k + 4, 'url', 'name'))) fail(tok, 'of import.meta only import.meta.url is supported');
        info.edits.push({ start: tok.start, end: t[k + 4].end, text: META_URL });
        info.metaUrl = true;
        k += 4;
        continue;
      }
      if (depth !== 0) fail(tok, 'import inside a block');
      /** @type {ImportStatement} */
      const stmt = { start: tok.start, end: 0, line: tok.line, spec: '', bindings: [] };
      let j = k + 1;
      if (t[j] && t[j].type === 'string') {
        // import './x.js': run for its effects only
      } else {
        if (is(j, '*', 'punct')) fail(tok, 'import * as ... is not supported');
        if (t[j] && t[j].type === 'name') {
          stmt.bindings.push({ imported: 'default', local: t[j].value });
          j++;
          if (is(j, ',', 'punct')) {
            j++;
            if (is(j, '*', 'punct')) fail(tok, 'import * as ... is not supported');
            if (!is(j, '{', 'punct')) fail(t[j] || tok, 'expected { after the default import');
          }
        }
        if (is(j, '{', 'punct')) {
          const { list, next } = braceList(j);
          for (const b of list) stmt.bindings.push({ imported: b.name, local: b.alias });
          j = next;
        }
        if (!is(j, 'from', 'name')) fail(t[j] || tok, `expected from in the import, found ${t[j] ? t[j].value : 'the end'}`);
        j++;
        if (!t[j] || t[j].type !== 'string') fail(t[j] || tok, 'expected the module\'s name after from');
      }
      stmt.spec = stringValue(t[j].value);
      if ((is(j + 1, 'with', 'name') || is(j + 1, 'assert', 'name')) && !t[j + 1].nl) fail(tok, 'import attributes (with/assert) are not supported');
      const last = semi(j);
      stmt.end = t[last].end;
      info.imports.push(stmt);
      strip(k, last);
      k = last;
      continue;
    }
    // export
    if (depth !== 0) fail(tok, 'export inside a block');
    const next = t[k + 1];
    if (!next) fail(tok, 'export at the end of the file');
    if (is(k + 1, '*', 'punct')) fail(tok, 'export * (a re-export) is not supported');
    if (is(k + 1, '{', 'punct')) {
      const { list, next: after } = braceList(k + 1);
      if (is(after, 'from', 'name')) fail(tok, 'export { ... } from (a re-export) is not supported');
      for (const b of list) addExport(tok, b.alias, b.name);
      const last = semi(after - 1);
      strip(k, last);
      k = last;
      continue;
    }
    if (is(k + 1, 'default', 'name')) {
      let j = k + 2;
      if (is(j, 'async', 'name') && is(j + 1, 'function', 'name') && !t[j + 1].nl) j++;
      const named = (is(j, 'function', 'name') || is(j, 'class', 'name'))
        && (is(j + 1, '*', 'punct') ? t[j + 2] && t[j + 2].type === 'name' : t[j + 1] && t[j + 1].type === 'name' && t[j + 1].value !== 'extends');
      if (named) {
        addExport(tok, 'default', is(j + 1, '*', 'punct') ? t[j + 2].value : t[j + 1].value);
        strip(k, k + 1);
      } else {
        // An expression (or an anonymous function or class): it becomes a constant's value.
        addExport(tok, 'default', '__default');
        strip(k, k + 1, 'const __default =');
      }
      k++;
      continue;
    }
    let j = k + 1;
    if (is(j, 'async', 'name')) j++;
    if (is(j, 'function', 'name') || is(j, 'class', 'name')) {
      const n = is(j + 1, '*', 'punct') ? j + 2 : j + 1;
      addExport(tok, name(n, 'the exported function\'s or class\'s name'), t[n].value);
      strip(k, k);
      continue;
    }
    if (is(j, 'const', 'name') || is(j, 'let', 'name') || is(j, 'var', 'name')) {
      // Each declarator's name: a name at the start and after each ',' outside brackets, up to
      // the end of the statement (a ';', or a line starting a new statement).
      let m = j + 1;
      let d = 0;
      for (;;) {
        if (is(m, '{', 'punct') || is(m, '[', 'punct')) fail(t[m], 'export of a destructuring declaration is not supported');
        const v = name(m, 'the exported variable\'s name');
        addExport(tok, v, v);
        m++;
        let more = false;
        for (; m < t.length; m++) {
          const x = t[m];
          if (x.type === 'punct') {
            if ('([{'.includes(x.value)) d++;
            else if (')]}'.includes(x.value)) d--;
            else if (d === 0 && x.value === ';') break;
            else if (d === 0 && x.value === ',') {
              more = true;
              m++;
              break;
            }
          } else if (x.type === 'template') {
            if (x.value.startsWith('}')) d--;
            if (x.value.endsWith('${')) d++;
          } else if (d === 0 && x.nl && x.type === 'name' && STATEMENT_START.has(x.value)) break;
          if (d < 0) break;
        }
        if (!more) break;
      }
      strip(k, k);
      continue;
    }
    fail(tok, `unsupported export: export ${next.value} ...`);
  }
  return info;
}

/** A string literal's value (single or double quoted). @param {string} literal */
function stringValue(literal) {
  return JSON.parse(literal.startsWith("'") ? '"' + literal.slice(1, -1).replace(/\\'/g, "'").replace(/"/g, '\\"') + '"' : literal);
}

/** The source with the edits applied; each edit's line breaks kept, so lines stay where they were. */
function applyEdits(src, edits) {
  let out = '';
  let at = 0;
  for (const e of [...edits].sort((a, b) => a.start - b.start)) {
    out += src.slice(at, e.start) + e.text + src.slice(e.start, e.end).replace(/[^\n]/g, '');
    at = e.end;
  }
  return out + src.slice(at);
}

/** A JS property key for an export name. */
const key = (n) => (/^[A-Za-z_$][\w$]*$/.test(n) ? n : JSON.stringify(n));

/**
 * Bundles the local ES module `entry` (a path) and the local modules it imports into one
 * script for an inline `<script type="module">`.
 * @param {string} entry
 * @param {{ root?: string, adapt?: Record<string, string> }} [options]
 *   root: imports may not leave this folder (default: the entry's folder);
 *   adapt: { 'path/from/root.js': 'JS function expression' }: that module's exports object is
 *   passed through the function before its importers see it.
 * @returns {{ code: string, modules: string[], lazy: string[] }}  modules: paths from root, in the order
 *   they run; lazy: those of them only a dynamic import() reaches
 */
export function bundle(entry, { root = dirname(resolve(entry)), adapt = {} } = {}) {
  root = resolve(root);
  /** @type {Map<string, { rel: string, src: string, info: ModuleInfo, deps: Map<ImportStatement, string>, dynamic: Map<DynamicImport, string> }>} */
  const modules = new Map();
  const order = [];
  const visiting = new Set();
  const relOf = (p) => relative(root, p).split(sep).join('/');

  const visit = (path, from) => {
    if (modules.has(path)) return;
    const rel = relOf(path);
    if (visiting.has(path)) throw new BundleError(`${from}: an import cycle through ${rel} is not supported`);
    if (!existsSync(path) || !statSync(path).isFile()) throw new BundleError(`${from}: ${rel} does not exist`);
    visiting.add(path);
    const src = readFileSync(path, 'utf8');
    const info = parseModule(src, rel);
    const deps = new Map();
    /** The module `spec` names, visited (bundled before this one). */
    const local = (spec, line) => {
      const where = `${rel}:${line}`;
      if (!/^\.\.?\//.test(spec)) throw new BundleError(`${where}: import of "${spec}" is not a local module (./ or ../): not supported`);
      const dep = resolve(dirname(path), spec);
      if (dep !== root && !dep.startsWith(root + sep)) throw new BundleError(`${where}: "${spec}" is outside ${root}`);
      visit(dep, where);
      return dep;
    };
    const dynamic = new Map(info.dynamic.map((d) => [d, local(d.spec, d.line)]));
    for (const stmt of info.imports) {
      const where = `${rel}:${stmt.line}`;
      const dep = local(stmt.spec, stmt.line);
      const target = modules.get(dep);
      for (const b of stmt.bindings) {
        if (!target.info.exports.has(b.imported)) throw new BundleError(`${where}: ${target.rel} does not export ${b.imported}`);
      }
      deps.set(stmt, dep);
    }
    for (const r of Object.keys(adapt)) if (r === rel && !info.exports.size) throw new BundleError(`${rel}: adapt of a module without exports`);
    visiting.delete(path);
    modules.set(path, { rel, src, info, deps, dynamic });
    order.push(path);
  };
  const entryPath = resolve(entry);
  visit(entryPath, 'the entry');
  for (const r of Object.keys(adapt)) {
    if (!order.some((p) => modules.get(p).rel === r)) throw new BundleError(`adapt: ${r} is not one of the bundled modules`);
  }

  const vars = new Map(order.map((p, n) => [p, `__hypercam_m${n}`]));
  const parts = [];
  for (const p of order) {
    const m = modules.get(p);
    const head = [];
    // The page is in the folder's root: the module's path from there is its URL.
    if (m.info.metaUrl) head.push(`const ${META_URL} = new URL(${JSON.stringify(m.rel)}, import.meta.url).href;`);
    for (const [stmt, dep] of m.deps) {
      if (!stmt.bindings.length) continue;
      head.push(`const { ${stmt.bindings.map((b) => (b.imported === b.local ? key(b.local) : `${key(b.imported)}: ${b.local}`)).join(', ')} } = ${vars.get(dep)};`);
    }
    // A dynamic import's module has run already (it is bundled before its importer): its
    // exports, as the Promise import() gives.
    const body = applyEdits(m.src, [...m.info.edits, ...[...m.dynamic].map(([d, dep]) => ({ start: d.start, end: d.end, text: `Promise.resolve(${vars.get(dep)})` }))]);
    // An inline script may not contain these (the HTML parser would end it or change its mode).
    const bad = /<\/script|<!--/i.exec(body);
    if (bad) throw new BundleError(`${m.rel}:${body.slice(0, bad.index).split('\n').length}: "${bad[0]}" cannot be in an inline script`);
    const exported = [...m.info.exports].map(([e, l]) => `${key(e)}: ${l}`).join(', ');
    const wrapped = `await (async () => { ${head.join(' ')}\n${body}\nreturn Object.freeze({ ${exported} });\n})()`;
    const value = adapt[m.rel] ? `(${adapt[m.rel]})(${wrapped})` : wrapped;
    parts.push(`// ==== module ${m.rel} ====\nconst ${vars.get(p)} = ${value};\n`);
  }
  const code = parts.join('');
  // The modules only a dynamic import() reaches: the page fetches them late (no preload).
  const staticOnly = new Set();
  const reach = (p) => {
    if (staticOnly.has(p)) return;
    staticOnly.add(p);
    for (const dep of modules.get(p).deps.values()) reach(dep);
  };
  reach(entryPath);
  return { code, modules: order.map((p) => modules.get(p).rel), lazy: order.filter((p) => !staticOnly.has(p)).map((p) => modules.get(p).rel) };
}

// --- The page: the wasm in a data block, its loader ----------------------------------------

/**
 * Runs in the page (its source is put into the inline script): a wasm's bytes from the data
 * block `#id` (base64 of its gzip), decompressed by the browser. A Promise, made once per block.
 * @param {string} id
 * @returns {Promise<ArrayBuffer>}
 */
function hypercamWasmBytes(id) {
  const me = /** @type {any} */ (hypercamWasmBytes);
  me.promises = me.promises || {};
  if (!me.promises[id]) {
    const block = document.getElementById(id);
    const base64 = block.textContent.replace(/\s+/g, '');
    const fromBase64 = /** @type {any} */ (Uint8Array).fromBase64;
    const packed = typeof fromBase64 === 'function'
      ? fromBase64.call(Uint8Array, base64)
      : Uint8Array.from(atob(base64), (ch) => ch.charCodeAt(0));
    const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream(/** @type {any} */ (block.dataset.encoding)));
    me.promises[id] = new Response(stream).arrayBuffer();
  }
  return me.promises[id];
}

/** A glue's exports, with its init() given the inlined wasm of `block` when it is called with nothing. */
const adaptGlue = (block) => `(glue) => Object.freeze({ ...glue, default: (options) => glue.default(options === undefined ? { module_or_path: hypercamWasmBytes(${JSON.stringify(block)}) } : options) })`;

// --- The HTML -------------------------------------------------------------------------------

const sha256 = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
const escapeAttr = (s) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;');

/**
 * Replaces the one match of `re` in `html` by `by` (a string or a function of the match);
 * throws if there is not exactly one (index.html changed: this file must follow it).
 */
function replaceOne(html, re, by, what) {
  const all = [...html.matchAll(new RegExp(re.source, re.flags.includes('g') ? re.flags : re.flags + 'g'))];
  if (all.length !== 1) throw new BundleError(`index.html: expected one ${what}, found ${all.length}`);
  const m = all[0];
  const text = typeof by === 'function' ? by(m) : by;
  return html.slice(0, m.index) + text + html.slice(m.index + m[0].length);
}

/**
 * The single file's policy from index.html's: default-src 'none'; no 'self' anywhere (a file://
 * page has no origin of its own; nothing but the file is needed); script-src and style-src the
 * inline elements' hashes; connect-src dropped (nothing is fetched, default-src 'none' refuses
 * it). Everything else (the style attributes' hashes, Trusted Types, ...) as it is.
 */
export function singleFileCsp(source, { scripts, styles }) {
  const directives = source.split(';').map((d) => d.trim()).filter(Boolean).map((d) => d.split(/\s+/));
  const byName = new Map(directives.map(([n, ...v]) => [n.toLowerCase(), v]));
  if (!byName.has('script-src') || !byName.get('script-src').includes("'wasm-unsafe-eval'")) {
    throw new BundleError("index.html: its CSP's script-src has no 'wasm-unsafe-eval'");
  }
  for (const v of byName.values()) {
    if (v.includes("'unsafe-inline'")) throw new BundleError("index.html: its CSP allows 'unsafe-inline'");
  }
  const out = [];
  const seen = new Set();
  for (const [n, ...values] of directives) {
    const name = n.toLowerCase();
    if (name === 'connect-src' || seen.has(name)) continue;
    seen.add(name);
    let v = values.filter((x) => x !== "'self'");
    if (name === 'default-src') v = ["'none'"];
    if (name === 'script-src') v = [...scripts.map(sha256), ...v];
    if (name === 'style-src') v = [...styles.map(sha256), ...v];
    if (v.length === 0) v = ["'none'"];
    out.push([name, ...v].join(' '));
  }
  if (!seen.has('default-src')) out.unshift("default-src 'none'");
  if (!seen.has('style-src') && styles.length) out.push(`style-src ${styles.map(sha256).join(' ')}`);
  return out.join('; ');
}

/**
 * The wasm compressed both ways DecompressionStream reads, by zlib at level 9. They are the same
 * deflate stream: deflate-raw is 18 bytes smaller (gzip's 10-byte header and 8-byte trailer,
 * 24 characters of base64 in 2.8 MB), and the trailer's CRC-32 and length make a truncated or
 * damaged copy fail with an error instead of a broken module: gzip is used.
 */
export function compressWasm(wasm) {
  const gzip = zlib.gzipSync(wasm, { level: 9 });
  const deflateRaw = zlib.deflateRawSync(wasm, { level: 9 });
  return { gzip, deflateRaw, encoding: 'gzip', data: gzip };
}

/**
 * Writes `dist/hypercam.html` from the built files in `dist` (index.html, app/main.js and the
 * modules it imports, style.css, favicon.svg, fallback.png, pkg/).
 * @param {string} [dist]
 * @param {{ out?: string }} [options]
 * @typedef {{ raw: number, gzip: number, deflateRaw: number, encoding: string, base64: number }} WasmSizes
 * @returns {Promise<{ path: string, bytes: number, wasm: WasmSizes, picture: WasmSizes, exercise: WasmSizes, conventions: WasmSizes, js: number,
 *   modules: string[], lazy: string[], csp: string, inputs: string[] }>}
 */
export async function singleFile(dist = DEFAULT_DIST, { out = join(dist, SINGLE_FILE) } = {}) {
  dist = resolve(dist);
  const read = (rel) => {
    const p = join(dist, rel);
    if (!existsSync(p)) throw new BundleError(`${p} is missing: run npm run build first`);
    return readFileSync(p);
  };
  let html = read('index.html').toString('utf8');
  const css = read('style.css').toString('utf8');
  if (/<\/style/i.test(css)) throw new BundleError('style.css: "</style" cannot be in an inline style');
  const cssUrl = /url\(\s*(?!['"]?data:)([^)]*)\)|@import/i.exec(css);
  if (cssUrl) throw new BundleError(`style.css: ${cssUrl[0]} would be a request: only data: URLs in the single file`);
  const wasms = WASMS.map((w) => {
    const wasm = read(w.wasm);
    const packed = compressWasm(wasm);
    return { ...w, raw: wasm.length, packed, base64: packed.data.toString('base64') };
  });

  const { code, modules, lazy } = bundle(join(dist, ENTRY), { root: dist, adapt: Object.fromEntries(WASMS.map((w) => [w.glue, adaptGlue(w.block)])) });
  for (const w of WASMS) if (!modules.includes(w.glue)) throw new BundleError(`${ENTRY} does not import ${w.glue}`);
  // The exact text between the tags: the hashes are of it.
  const script = `\n// Hypercam in one file (scripts/single-file.mjs): the bundled modules, the wasm from #hypercam-wasm.\n`
    + `${hypercamWasmBytes.toString()}\n${code}`;
  if (/\r/.test(code + css)) throw new BundleError('a carriage return in the JS or CSS: the HTML parser would change it, and the hashes would not match');
  const style = `\n${css}`;

  const dataUrl = (rel, type) => `data:${type};base64,${read(rel).toString('base64')}`;
  html = replaceOne(html, /<link rel="icon" href="favicon\.svg" type="image\/svg\+xml">/, `<link rel="icon" href="${dataUrl('favicon.svg', 'image/svg+xml')}" type="image/svg+xml">`, 'favicon link');
  html = replaceOne(html, /<link rel="stylesheet" href="style\.css">/, () => `<style>${style}</style>`, 'style.css link');
  // Every module preload goes: the modules are inline now (a preload of a file would be a request).
  const preloads = [...html.matchAll(/\n?<link rel="modulepreload" href="([^"]*)">/g)].map((m) => m[1]);
  if (preloads.length === 0) throw new BundleError('index.html: no modulepreload link (the page changed: look at single-file.mjs)');
  // The site's page preloads every module it imports (none is found late, after its importer).
  const missing = modules.filter((m) => m !== ENTRY && !lazy.includes(m) && !preloads.includes(m));
  const extra = preloads.filter((m) => !modules.includes(m));
  if (missing.length || extra.length) {
    throw new BundleError(`index.html: its modulepreload links are not the page's modules (${[...missing.map((m) => `missing ${m}`), ...extra.map((m) => `not a module: ${m}`)].join(', ')})`);
  }
  html = html.replace(/\n?<link rel="modulepreload" href="[^"]*">/g, '');
  // So does the wasm's preload (the wasm is inline), and the comment on it.
  html = replaceOne(html, /\n?(?:<!--(?:(?!-->)[\s\S])*-->\n)?<link rel="preload" href="pkg\/hypercam_web_bg\.wasm"[^>]*>/, '', 'wasm preload link');
  html = replaceOne(html, /<script type="module" src="app\/main\.js"><\/script>/, () => `<script type="module">${script}</script>`, 'app/main.js script');
  html = replaceOne(html, /data-src="fallback\.png"/, `data-src="${dataUrl('fallback.png', 'image/png')}"`, 'fallback picture');
  html = replaceOne(html, /(<a id="open-full"[^>]*?) href="\.\/"/, (m) => `${m[1]} href="${SINGLE_FILE}"`, 'open-full link');
  const blocks = wasms.map((w) => `<script id="${w.block}" type="application/octet-stream" data-encoding="${w.packed.encoding}">\n${w.base64.replace(/.{1,120}/g, '$&\n')}</script>\n`).join('');
  html = replaceOne(html, /<\/body>/, () => `${blocks}</body>`, '</body>');
  const cspRe = /<meta http-equiv="Content-Security-Policy" content="([^"]*)">/;
  const source = (cspRe.exec(html) || [])[1];
  if (!source) throw new BundleError('index.html: no Content-Security-Policy meta');
  const csp = singleFileCsp(source.replace(/&#39;/g, "'").replace(/&quot;/g, '"'), { scripts: [script], styles: [style] });
  html = replaceOne(html, /<!--(?:(?!-->)[\s\S])*-->\n(?=<meta http-equiv="Content-Security-Policy")/, `<!-- The single file (scripts/single-file.mjs): nothing but this file, which needs no origin;
     its one inline script and one inline style by hash, the wasm may be compiled, eframe's two
     style attributes by hash, and DOM sinks only through Trusted Types. -->\n`, 'CSP comment');
  html = replaceOne(html, cspRe, () => `<meta http-equiv="Content-Security-Policy" content="${escapeAttr(csp)}">`, 'CSP meta');

  // Nothing may point out of the file: every reference left in the markup (the inline script's,
  // style's and wasm's text aside: a template in the JS may well hold `src="${x}"`) is a data:
  // URL, a fragment, or the file itself.
  const markup = html.replace(/(<script\b[^>]*>)[\s\S]*?(<\/script>)/g, '$1$2').replace(/(<style>)[\s\S]*?(<\/style>)/g, '$1$2');
  for (const m of markup.matchAll(/\s(src|href|data-src|srcset|poster|action)\s*=\s*"([^"]*)"/gi)) {
    const v = m[2];
    if (v === '' || v.startsWith('#') || v.startsWith('data:') || v === SINGLE_FILE) continue;
    throw new BundleError(`index.html: ${m[1]}="${v.slice(0, 60)}" would be a request: the single file only has data: URLs`);
  }
  for (const m of markup.matchAll(/<(link|script|iframe|object|embed|base)\b[^>]*>/gi)) {
    if (/^<script type="module">$|^<script id="hypercam-([a-z]+-)?wasm"/.test(m[0]) || /^<link rel="icon" href="data:/.test(m[0])) continue;
    throw new BundleError(`index.html: ${m[0].slice(0, 80)} is not handled by the single file`);
  }

  writeFileSync(out, html);
  const sizes = (w) => ({ raw: w.raw, gzip: w.packed.gzip.length, deflateRaw: w.packed.deflateRaw.length, encoding: w.packed.encoding, base64: w.base64.length });
  return {
    path: out,
    bytes: Buffer.byteLength(html),
    wasm: sizes(wasms[0]),
    picture: sizes(wasms[1]),
    exercise: sizes(wasms[2]),
    conventions: sizes(wasms[3]),
    js: Buffer.byteLength(script),
    modules,
    lazy,
    csp,
    inputs: ['index.html', 'style.css', 'favicon.svg', 'fallback.png', ...WASMS.map((w) => w.wasm), ...modules].map((r) => join(dist, r)),
  };
}

/** The summary line of the build's output. */
export function summary(r) {
  const kib = (n) => `${(n / 1024).toFixed(1)} KiB`;
  return `${relative(process.cwd(), r.path) || r.path}: ${(r.bytes / 1024 / 1024).toFixed(2)} MiB in one file`
    + ` (wasm ${kib(r.wasm.raw)} → ${r.wasm.encoding} ${kib(r.wasm.encoding === 'gzip' ? r.wasm.gzip : r.wasm.deflateRaw)}`
    + ` [gzip ${r.wasm.gzip} B, deflate-raw ${r.wasm.deflateRaw} B] → base64 ${kib(r.wasm.base64)};`
    + ` picture wasm ${kib(r.picture.raw)} → base64 ${kib(r.picture.base64)};`
    + ` exercise wasm ${kib(r.exercise.raw)} → base64 ${kib(r.exercise.base64)};`
    + ` conventions wasm ${kib(r.conventions.raw)} → base64 ${kib(r.conventions.base64)}; JS ${kib(r.js)} from ${r.modules.length} modules)`;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  let dist = DEFAULT_DIST;
  for (const a of process.argv.slice(2)) {
    if (a.startsWith('--dist=')) dist = resolve(a.slice(7));
    else {
      console.error(`single-file.mjs: unknown argument ${a} (--dist=DIR)`);
      process.exit(1);
    }
  }
  try {
    const t0 = Date.now();
    const r = await singleFile(dist);
    console.log(`${summary(r)}, ${Date.now() - t0} ms`);
  } catch (e) {
    console.error(`single-file: ${e.message}`);
    process.exit(1);
  }
}
