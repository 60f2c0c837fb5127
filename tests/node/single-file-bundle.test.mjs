// @ts-check
// The single file's bundler and policy (scripts/single-file.mjs), without a browser: small
// fixture modules in a temp folder are bundled and run, and every syntax it does not support
// throws at build time with the file and line. (A unit test; it sits with the browser tests
// so that `npm test` runs it.)
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { after, describe, test } from 'node:test';
import zlib from 'node:zlib';
import { BundleError, bundle, compressWasm, parseModule, singleFileCsp, tokenize } from '../../scripts/single-file.mjs';
import { DIST, ROOT } from '../paths.mjs';

const dirs = [];
after(() => {
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
});

/** A temp folder with the files { 'path': 'source' }; returns its path. */
function fixture(files) {
  const dir = mkdtempSync(join(tmpdir(), 'hypercam-bundle-'));
  dirs.push(dir);
  for (const [rel, src] of Object.entries(files)) {
    mkdirSync(dirname(join(dir, rel)), { recursive: true });
    writeFileSync(join(dir, rel), src);
  }
  return dir;
}

const AsyncFunction = Object.getPrototypeOf(async () => {}).constructor;
/** Runs a bundle's code (it may use top-level await, as an inline module script may). */
async function run(code) {
  globalThis.out = {};
  globalThis.log = [];
  await new AsyncFunction(code)();
  return { out: globalThis.out, log: globalThis.log };
}

/** Bundles `files` from `main.js` and expects a BundleError matching `re`. */
function throwsAt(files, re) {
  const dir = fixture(files);
  assert.throws(() => bundle(join(dir, 'main.js')), (e) => {
    assert.ok(e instanceof BundleError, `a BundleError, not ${e}`);
    assert.match(e.message, re);
    return true;
  });
}

describe('bundle', () => {
  test('every supported import and export form, in dependency order, each module once', async () => {
    const dir = fixture({
      'main.js': [
        "import def, { fn, C, k, l, v, p, r as renamed, gen, afn } from './lib/x.js';",
        "import other from './y.js'",
        "import './side.js';",
        'log.push("main");',
        'out.values = [def, fn(2), new C().name, k, l, v, p, renamed, [...gen()], other.name];',
        'out.afn = await afn();',
      ].join('\n'),
      'lib/x.js': [
        "import y from '../y.js';",
        'log.push("x");',
        'export function fn(n) { return n * y.twice; }',
        'export class C { constructor() { this.name = "C"; } }',
        'export const k = 1, kk = [1, 2].map((n) => n * 2);',
        'export let l = { a: 1, b: 2 }',
        'export var v = `t${1 + 1}`',
        'const p = "p", q = "q";',
        'export { p, q as r };',
        'export function* gen() { yield 1; yield 2; }',
        'export async function afn() { return "async"; }',
        'export default 40 + 2;',
      ].join('\n'),
      'y.js': 'log.push("y");\nexport default class Y { static twice = 2; }\n',
      'side.js': 'log.push("side");\n',
    });
    const { code, modules } = bundle(join(dir, 'main.js'));
    assert.deepEqual(modules, ['y.js', 'lib/x.js', 'side.js', 'main.js']);
    const { out, log } = await run(code);
    assert.deepEqual(log, ['y', 'x', 'side', 'main']);
    assert.deepEqual(out.values, [42, 4, 'C', 1, { a: 1, b: 2 }, 't2', 'p', 'q', [1, 2], 'Y']);
    assert.equal(out.afn, 'async');
  });

  test('import and export in strings, templates, regular expressions and comments are left alone', async () => {
    const dir = fixture({
      'main.js': [
        "import { s } from './x.js';",
        '// import z from "./nope.js"',
        '/* export const no = 1; import("./nope.js") */',
        'const t = `import ${`export ${"import(\'./nope.js\')"}`} from "./nope.js"`;',
        "const re = /import \\/ '\"`/g;",
        'const o = { import: 1, export: 2 };',
        'const d = 6 / 2 / 3;',
        'out.values = [s, t, re.source, o.import + o.export, d, typeof import.meta.url];',
      ].join('\n'),
      'x.js': 'export const s = "export { x }; import y from \'./nope.js\'";\n',
    });
    const { code } = bundle(join(dir, 'main.js'));
    // import.meta is only valid in a module: run as one.
    const file = join(dir, 'bundle.mjs');
    writeFileSync(file, `globalThis.out = {};\n${code}\nexport default globalThis.out;`);
    const { default: out } = await import(file);
    assert.deepEqual(out.values, [
      "export { x }; import y from './nope.js'",
      'import export import(\'./nope.js\') from "./nope.js"',
      "import \\/ '\"`",
      3,
      1,
      'string',
    ]);
  });

  test('import.meta.url is the module\'s own URL (as a file next to the page)', async () => {
    const dir = fixture({
      'main.js': "import { here } from './lib/x.js';\nglobalThis.out = { here, main: new URL('./y', import.meta.url).href };\n",
      'lib/x.js': "export const here = new URL('./data.bin', import.meta.url).href;\n",
    });
    const { code } = bundle(join(dir, 'main.js'));
    const page = join(dir, 'page.mjs'); // where the single file would be: the folder's root
    writeFileSync(page, `${code}\nexport default globalThis.out;`);
    const { default: out } = await import(page);
    assert.equal(out.here, pathToFileURL(join(dir, 'lib', 'data.bin')).href);
    assert.equal(out.main, pathToFileURL(join(dir, 'y')).href);
    throwsAt({ 'main.js': '\nconst u = import.meta.resolve("./x.js");\n' }, /^main\.js:2: of import\.meta only import\.meta\.url/);
  });

  test('export default of a named function or class, and of an anonymous one', async () => {
    const dir = fixture({
      'main.js': "import f from './f.js';\nimport g from './g.js';\nimport K from './k.js';\nout.values = [f(), g(), new K().k, f.name];\n",
      'f.js': 'export default function named() { return "f"; }\n',
      'g.js': 'export default function () { return "g"; }\n',
      'k.js': 'export default class { k = "k" }\n',
    });
    const { out } = await run(bundle(join(dir, 'main.js')).code);
    assert.deepEqual(out.values, ['f', 'g', 'k', 'named']);
  });

  test('a module keeps its line numbers (the statements taken out leave their line breaks)', () => {
    const src = "import {\n  a,\n  b,\n} from './x.js';\nexport {\n  a as c,\n};\nconst z = 1;\n";
    const dir = fixture({ 'main.js': src, 'x.js': 'export const a = 1, b = 2;\n' });
    const { code } = bundle(join(dir, 'main.js'));
    const body = code.slice(code.indexOf('// ==== module main.js ===='));
    const lines = body.split('\n');
    // The wrapper's first line, then the module's lines: `const z` stays on its line 8.
    assert.equal(lines[2 + 8 - 1], 'const z = 1;');
  });

  test('the adapt option passes a module\'s exports through a function', async () => {
    const dir = fixture({
      'main.js': "import init from './glue.js';\nout.value = await init();\n",
      'glue.js': 'export default async function init(x) { return x; }\n',
    });
    const { code } = bundle(join(dir, 'main.js'), { adapt: { 'glue.js': '(m) => ({ ...m, default: (x) => m.default(x === undefined ? "bytes" : x) })' } });
    assert.equal((await run(code)).out.value, 'bytes');
    assert.throws(() => bundle(join(dir, 'main.js'), { adapt: { 'nope.js': '(m) => m' } }), /nope\.js is not one of the bundled modules/);
  });

  test('a dynamic import() of a local module resolves to its exports; the modules only it reaches are listed as lazy', async () => {
    const dir = fixture({
      'main.js': "import { a } from './a.js';\nconst load = () => import('./lazy.js');\nout.value = [a, (await load()).b, (await import(\"./a.js\")).a];\n",
      'a.js': 'export const a = 1;\n',
      'lazy.js': "import { c } from './c.js';\nexport const b = c + 1;\n",
      'c.js': 'export const c = 1;\n',
    });
    const { code, modules, lazy } = bundle(join(dir, 'main.js'));
    assert.deepEqual((await run(code)).out.value, [1, 2, 1]);
    assert.deepEqual(modules.sort(), ['a.js', 'c.js', 'lazy.js', 'main.js']);
    assert.deepEqual(lazy.sort(), ['c.js', 'lazy.js'], 'a.js is imported statically too');
  });

  test('what it does not support throws, naming the file and the line', () => {
    throwsAt({ 'main.js': 'const a = 1;\nconst m = await import(name);\n', 'x.js': '' }, /^main\.js:2: a dynamic import\(\) of anything but one string literal is not supported/);
    throwsAt({ 'main.js': '\n\nimport * as x from "./x.js";\n', 'x.js': 'export const a = 1;' }, /^main\.js:3: import \* as/);
    throwsAt({ 'main.js': 'import d, * as x from "./x.js";\n', 'x.js': 'export default 1;' }, /^main\.js:1: import \* as/);
    throwsAt({ 'main.js': 'import { a } from "./x.js";\n', 'x.js': '// re-export\nexport * from "./y.js";\n', 'y.js': '' }, /^x\.js:2: export \* \(a re-export\)/);
    throwsAt({ 'main.js': 'import { a } from "./x.js";\n', 'x.js': 'export { a } from "./y.js";\n', 'y.js': 'export const a = 1;' }, /^x\.js:1: export \{ \.\.\. \} from \(a re-export\)/);
    throwsAt({ 'main.js': 'import x from "reveal.js";\n' }, /^main\.js:1: import of "reveal\.js" is not a local module/);
    throwsAt({ 'main.js': '\nimport x from "https://example.com/x.js";\n' }, /^main\.js:2: import of "https:\/\/example\.com\/x\.js" is not a local module/);
    throwsAt({ 'main.js': 'import x from "/abs.js";\n' }, /^main\.js:1: import of "\/abs\.js" is not a local module/);
    throwsAt({ 'main.js': 'import { nope } from "./x.js";\n', 'x.js': 'export const a = 1;' }, /^main\.js:1: x\.js does not export nope/);
    throwsAt({ 'main.js': 'import x from "./x.js";\n', 'x.js': 'export const a = 1;' }, /^main\.js:1: x\.js does not export default/);
    throwsAt({ 'main.js': 'import { a } from "./missing.js";\n' }, /^main\.js:1: missing\.js does not exist/);
    throwsAt({ 'main.js': 'import { a } from "./x.js";\n', 'x.js': 'import { b } from "./main.js";\nexport const a = 1;' }, /x\.js:1: an import cycle through main\.js/);
    throwsAt({ 'main.js': 'import { a } from "../outside.js";\n' }, /^main\.js:1: "\.\.\/outside\.js" is outside/);
    throwsAt({ 'main.js': 'export const { a, b } = { a: 1, b: 2 };\n' }, /^main\.js:1: export of a destructuring declaration/);
    throwsAt({ 'main.js': 'import data from "./x.json" with { type: "json" };\n', 'x.json': '{}' }, /^main\.js:1: import attributes/);
    throwsAt({ 'main.js': 'if (true) {\n  import("./x" + ".js");\n}\n' }, /^main\.js:2: a dynamic import\(\)/);
    throwsAt({ 'main.js': 'const m = () => import("./missing.js");\n' }, /^main\.js:1: missing\.js does not exist/);
    throwsAt({ 'main.js': 'const a = 1;\nexport { a };\nexport { a };\n' }, /^main\.js:3: duplicate export a/);
    throwsAt({ 'main.js': 'const a = 1;\n\nconst s = "</script>";\n' }, /^main\.js:3: "<\/script" cannot be in an inline script/);
    throwsAt({ 'main.js': 'const s = `unterminated\n' }, /^main\.js:1: unterminated template literal/);
  });
});

describe('the lexer', () => {
  test('a division is not a regular expression, a regular expression after a keyword is', () => {
    const values = (src) => tokenize(src).map((t) => `${t.type}:${t.value}`);
    assert.deepEqual(values('a / b / c'), ['name:a', 'punct:/', 'name:b', 'punct:/', 'name:c']);
    assert.deepEqual(values('return /x"/g'), ['name:return', 'regex:/x"/g']);
    assert.deepEqual(values('f(a) / 2'), ['name:f', 'punct:(', 'name:a', 'punct:)', 'punct:/', 'number:2']);
    assert.deepEqual(values('x = /[/]"/'), ['name:x', 'punct:=', 'regex:/[/]"/']);
  });

  test('the statements it finds in the wasm-bindgen glue and the page\'s folder of modules', { skip: !existsSync(join(DIST, 'app', 'main.js')) && 'no dist/: run npm run build' }, () => {
    const glue = parseModule(readFileSync(join(DIST, 'pkg', 'hypercam_web.js'), 'utf8'), 'glue');
    assert.deepEqual([...glue.exports.keys()].sort(), ['WebHandle', 'default', 'font', 'initSync']); // font(): the picture module's font (decision 82)
    assert.equal(glue.imports.length, 0);
    const main = parseModule(readFileSync(join(ROOT, 'site', 'app', 'main.js'), 'utf8'), 'app/main.js');
    assert.ok(main.imports.some((i) => i.spec === '../pkg/hypercam_web.js' && i.bindings.some((b) => b.imported === 'default')));
    const { modules } = bundle(join(DIST, 'app', 'main.js'), { root: DIST });
    assert.equal(modules[modules.length - 1], 'app/main.js');
    assert.ok(modules.includes('pkg/hypercam_web.js'));
    // Every module of the folder is the page's, bundled once, and each runs after what it imports.
    const folder = readdirSync(join(ROOT, 'site', 'app')).filter((f) => f.endsWith('.js')).map((f) => `app/${f}`).sort();
    assert.deepEqual(modules.filter((m) => m.startsWith('app/')).sort(), folder);
    assert.equal(new Set(modules).size, modules.length);
    for (const m of modules.filter((x) => x.startsWith('app/'))) {
      const info = parseModule(readFileSync(join(ROOT, 'site', m), 'utf8'), m);
      for (const i of info.imports) {
        const dep = join('app', i.spec).split('\\').join('/').replace(/^app\/\.\.\//, '');
        assert.ok(modules.indexOf(dep) < modules.indexOf(m), `${m} runs after ${dep}`);
      }
    }
  });
});

describe('the policy and the compression', () => {
  const source = /content="([^"]*)"/.exec(readFileSync(join(ROOT, 'site', 'index.html'), 'utf8').split('\n').find((l) => l.includes('Content-Security-Policy') && l.startsWith('<meta')))[1];

  test('the single file\'s CSP: hashes instead of \'self\', nothing to connect to, the rest as strict', () => {
    const csp = singleFileCsp(source, { scripts: ['a'], styles: ['b'] });
    const d = new Map(csp.split('; ').map((x) => [x.split(' ')[0], x.split(' ').slice(1)]));
    assert.deepEqual(d.get('default-src'), ["'none'"]);
    assert.deepEqual(d.get('script-src'), [`'sha256-ypeBEsobvcr6wjGzmiPcTaeG7/gUfE5yuYB3ha/uSLs='`, "'wasm-unsafe-eval'"]);
    assert.deepEqual(d.get('style-src'), [`'sha256-PiPoFgA5WUoziU9lZOGxNIu9egCI1CxKy3PurtWcAJ0='`]);
    assert.ok(d.get('img-src').includes('data:'));
    assert.equal(d.get('require-trusted-types-for')[0], "'script'");
    assert.equal(d.get('style-src-attr').filter((v) => v.startsWith("'sha256-")).length, 2);
    assert.ok(!d.has('connect-src'));
    assert.doesNotMatch(csp, /'self'|'unsafe-inline'|'unsafe-eval'|https?:|\*/);
    assert.throws(() => singleFileCsp("default-src 'self'; script-src 'self'", { scripts: [], styles: [] }), /wasm-unsafe-eval/);
    assert.throws(() => singleFileCsp("script-src 'wasm-unsafe-eval'; style-src 'unsafe-inline'", { scripts: [], styles: [] }), /unsafe-inline/);
  });

  test('gzip and deflate-raw at level 9: the same deflate stream, gzip 18 bytes larger (its header and CRC-32)', () => {
    const data = Buffer.from('hypercam '.repeat(5000) + Math.PI);
    const c = compressWasm(data);
    assert.equal(c.gzip.length - c.deflateRaw.length, 18);
    assert.equal(c.encoding, 'gzip');
    assert.deepEqual(zlib.gunzipSync(c.data), data);
  });
});
