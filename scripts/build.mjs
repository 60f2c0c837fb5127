// @ts-check
// `npm run build`: the static site in `dist/`, ready for any static host.
//
//   dist/index.html, app/*.js, style.css, favicon.svg copied from site/ (app/: the page's modules;
//                                                       every .js without its comments: strip-js.mjs)
//   dist/hypercam-reveal.js, dist/deck/index.html       the reveal.js plugin and the example deck
//   dist/deck/reveal/                                   reveal.js's dist/ files the deck uses,
//                                                       from node_modules (npm, pinned; no CDN)
//   dist/pkg/hypercam_web.js, hypercam_web_bg.wasm      wasm-bindgen --target web: the app
//   dist/pkg/hypercam_picture.js, _bg.wasm              the picture module (web/picture/),
//                                                       which the page loads on first use
//   dist/pkg/hypercam_exercise.js, _bg.wasm             the exercise module (web/exercise/),
//                                                       loaded with the first exercise
//   dist/pkg/hypercam_conventions.js, _bg.wasm          the conventions module (web/conventions/),
//                                                       loaded when the conventions view shows code
//   dist/fallback.png                                   the default state, by the core's CLI
//   dist/conventions.html                               docs/conventions.md (scripts/markdown.mjs)
//   dist/**/*.{br,gz}                                   brotli q11 / gzip -9 copies
//   dist/hypercam.html                                  the app in one file, for file:// and
//                                                       a deck folder (scripts/single-file.mjs)
//
// It installs what a fresh clone lacks (the wasm32 target, the wasm-bindgen CLI pinned to
// Cargo.lock, into .tools/) and skips every step whose inputs have not changed since its
// last run (a stamp of the inputs' size and mtime in target/site-stamps/); cargo itself is
// incremental. Options: --release (cargo's release profile instead of wasm-release, to
// compare sizes), --keep-names (keep the name and producers sections), --quiet.
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import zlib from 'node:zlib';
import { SINGLE_FILE, WASMS, singleFile, summary as singleFileSummary } from './single-file.mjs';
import { stripJs } from './strip-js.mjs';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const DIST = join(ROOT, 'dist');
const TOOLS = join(ROOT, '.tools');
const STAMPS = join(ROOT, 'target', 'site-stamps');
const STRIP = join(ROOT, 'scripts', 'strip-js.mjs');
const TARGET = 'wasm32-unknown-unknown';
const WASM_NAME = WASMS[0].name;
const PICTURE_NAME = WASMS[1].name;
const EXERCISE_NAME = WASMS[2].name;
const CONVENTIONS_NAME = WASMS[3].name;

const brotli = promisify(zlib.brotliCompress);
const gzip = promisify(zlib.gzip);

let quiet = false;
const say = (msg) => quiet || console.log(msg);
const run = (cmd, args, opts = {}) => execFileSync(cmd, args, { cwd: ROOT, stdio: quiet ? ['ignore', 'ignore', 'inherit'] : 'inherit', ...opts });
const output = (cmd, args) => execFileSync(cmd, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

/** The version of a package in Cargo.lock (the first `[[package]]` of that name). */
export function lockedVersion(name) {
  const lock = readFileSync(join(ROOT, 'Cargo.lock'), 'utf8');
  const m = lock.match(new RegExp(`\\[\\[package\\]\\]\\nname = "${name}"\\nversion = "([^"]+)"`));
  if (!m) throw new Error(`Cargo.lock has no package ${name}`);
  return m[1];
}

/** `rustup target add wasm32-unknown-unknown` unless it is installed. */
export function ensureWasmTarget() {
  let installed;
  try {
    installed = output('rustup', ['target', 'list', '--installed']);
  } catch {
    throw new Error(`rustup is needed to add the ${TARGET} target (https://rustup.rs)`);
  }
  if (!installed.split('\n').includes(TARGET)) {
    say(`== rustup target add ${TARGET}`);
    run('rustup', ['target', 'add', TARGET]);
  }
}

/** The wasm-bindgen CLI of the exact version in Cargo.lock, installed into .tools/ if missing. */
export function ensureWasmBindgen() {
  const version = lockedVersion('wasm-bindgen');
  const bin = join(TOOLS, 'bin', process.platform === 'win32' ? 'wasm-bindgen.exe' : 'wasm-bindgen');
  let have = null;
  if (existsSync(bin)) {
    try {
      have = output(bin, ['--version']).trim().split(/\s+/)[1];
    } catch {
      have = null;
    }
  }
  if (have !== version) {
    say(`== cargo install wasm-bindgen-cli ${version} into .tools/ (once; a few minutes)${have ? ` (had ${have})` : ''}`);
    // Not --locked: the CLI's own lock file names a version the registry does not serve.
    run('cargo', ['install', 'wasm-bindgen-cli', '--version', `=${version}`, '--root', TOOLS, '--force']);
  }
  return bin;
}

function fingerprint(paths) {
  return paths.map((p) => {
    const s = statSync(p);
    return [relative(ROOT, p), s.size, Math.floor(s.mtimeMs)];
  });
}

/**
 * Runs `fn` unless the stamp of `name` records the same `key` and inputs (size, mtime) and
 * every output exists. Returns whether it ran.
 */
async function step(name, { inputs, outputs, key = '' }, fn) {
  const stampFile = join(STAMPS, name.replace(/[^\w.-]+/g, '_') + '.json');
  const stamp = JSON.stringify({ key, inputs: fingerprint(inputs) });
  if (outputs.every((o) => existsSync(o)) && existsSync(stampFile) && readFileSync(stampFile, 'utf8') === stamp) return false;
  await fn();
  mkdirSync(STAMPS, { recursive: true });
  writeFileSync(stampFile, stamp);
  return true;
}

function listFiles(dir) {
  const out = [];
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) out.push(...listFiles(p));
    else out.push(p);
  }
  return out;
}

/**
 * The files of reveal.js's `dist/` that the example deck uses, copied to `dist/deck/reveal/`.
 * Only these: the other themes `@import` fonts from Google (no external fonts), and the
 * plugins are not used. The white theme carries its fonts inline.
 */
export const REVEAL_FILES = ['reveal.js', 'reveal.css', 'reset.css', 'theme/white.css'];

async function copyReveal(dist) {
  const from = join(ROOT, 'node_modules', 'reveal.js');
  if (!existsSync(join(from, 'dist', 'reveal.js'))) {
    // A fresh clone: the npm packages (reveal.js, pinned in package-lock.json) are not there yet.
    say('== npm ci (reveal.js, for the example deck)');
    run('npm', ['ci', '--no-audit', '--no-fund']);
  }
  const files = [...REVEAL_FILES.map((f) => ['dist/' + f, f]), ['LICENSE', 'LICENSE.txt']];
  for (const [src, dst] of files) {
    const input = join(from, src);
    const out = join(dist, 'deck', 'reveal', dst);
    await step('copy reveal.js/' + src, { inputs: [input], outputs: [out], key: out }, () => {
      mkdirSync(dirname(out), { recursive: true });
      copyFileSync(input, out);
    });
  }
}

const COMPRESSED = /\.(wasm|js|mjs|html|css|svg|json)$/;

/**
 * brotli (quality 11, the default 4 MiB window: 2^24 made the wasm 0.9 KB larger) and gzip
 * (level 9) copies of `file`.
 */
async function compress(file) {
  const data = readFileSync(file);
  const [br, gz] = await Promise.all([
    brotli(data, {
      params: {
        [zlib.constants.BROTLI_PARAM_QUALITY]: 11,
        [zlib.constants.BROTLI_PARAM_SIZE_HINT]: data.length,
      },
    }),
    gzip(data, { level: 9 }),
  ]);
  writeFileSync(file + '.br', br);
  writeFileSync(file + '.gz', gz);
}

const kb = (n) => `${(n / 1024).toFixed(1)} KiB`.padStart(12);

/**
 * Raw, gzip and brotli sizes of the wasm and the JS (table text and numbers): `total` is what
 * the first view fetches, `lazy` the picture module the page fetches on first use, `exercise`
 * the exercise module it fetches with the first exercise, `conventions` the conventions
 * module it fetches when the conventions view first shows code.
 */
export function sizes(dist = DIST) {
  const modules = existsSync(join(dist, 'app')) ? readdirSync(join(dist, 'app')).filter((f) => f.endsWith('.js')).sort() : [];
  const rows = [
    ['pkg/' + WASM_NAME + '_bg.wasm', 'wasm'],
    ['pkg/' + WASM_NAME + '.js', 'glue JS'],
    ['pkg/' + PICTURE_NAME + '_bg.wasm', 'picture wasm (on first use)'],
    ['pkg/' + PICTURE_NAME + '.js', 'picture glue (on first use)'],
    ['pkg/' + EXERCISE_NAME + '_bg.wasm', 'exercise wasm (with an exercise)'],
    ['pkg/' + EXERCISE_NAME + '.js', 'exercise glue (with an exercise)'],
    ['pkg/' + CONVENTIONS_NAME + '_bg.wasm', 'conventions wasm (with its code)'],
    ['pkg/' + CONVENTIONS_NAME + '.js', 'conventions glue (with its code)'],
    ...modules.map((f) => ['app/' + f, 'page JS']),
    ['index.html', 'html'],
    ['style.css', 'css'],
  ].map(([rel, what]) => {
    const p = join(dist, rel);
    const size = (f) => (existsSync(f) ? statSync(f).size : NaN);
    const module = [PICTURE_NAME, EXERCISE_NAME, CONVENTIONS_NAME].find((n) => rel.startsWith('pkg/' + n));
    return { file: rel, what, lazy: !!module, module, raw: size(p), gzip: size(p + '.gz'), brotli: size(p + '.br') };
  });
  const sum = (list) => list.reduce((t, r) => ({ raw: t.raw + r.raw, gzip: t.gzip + r.gzip, brotli: t.brotli + r.brotli }), { raw: 0, gzip: 0, brotli: 0 });
  const total = sum(rows.filter((r) => !r.lazy));
  // `lazy` is the picture module (issue 20's bound); the exercise module is apart.
  const lazy = sum(rows.filter((r) => r.module === PICTURE_NAME));
  const exercise = sum(rows.filter((r) => r.module === EXERCISE_NAME));
  const conventions = sum(rows.filter((r) => r.module === CONVENTIONS_NAME));
  const line = (name, r) => `${name.padEnd(36)}${kb(r.raw)}${kb(r.gzip)}${kb(r.brotli)}`;
  const text = [
    `${'file'.padEnd(36)}${'raw'.padStart(12)}${'gzip -9'.padStart(12)}${'brotli 11'.padStart(12)}`,
    ...rows.filter((r) => !r.lazy).map((r) => line(r.file, r)),
    line('total: the first view', total),
    ...rows.filter((r) => r.module === PICTURE_NAME).map((r) => line(r.file, r)),
    line('total: on first use', lazy),
    ...rows.filter((r) => r.module === EXERCISE_NAME).map((r) => line(r.file, r)),
    line('total: with an exercise', exercise),
    ...rows.filter((r) => r.module === CONVENTIONS_NAME).map((r) => line(r.file, r)),
    line('total: with the conventions\' code', conventions),
  ].join('\n');
  return { rows, total, lazy, exercise, conventions, text };
}

/**
 * dist/hypercam.html from the files built above (not compressed: it is for file://). Its
 * inputs: the page's files, every module of app/ (main.js may import any), the glue, the
 * wasm and the script itself.
 */
export async function buildSingleFile(dist = DIST) {
  const out = join(dist, SINGLE_FILE);
  const js = readdirSync(join(dist, 'app')).filter((f) => f.endsWith('.js')).map((f) => join(dist, 'app', f));
  const pkg = WASMS.flatMap((w) => ['pkg/' + w.name + '_bg.wasm', 'pkg/' + w.name + '.js']);
  const inputs = [...['index.html', 'style.css', 'favicon.svg', 'fallback.png', ...pkg]
    .map((f) => join(dist, f)), ...js, join(ROOT, 'scripts', 'single-file.mjs')];
  let result = null;
  if (!(await step('single file', { inputs, outputs: [out] }, async () => {
    result = await singleFile(dist, { out });
  }))) say(`== ${SINGLE_FILE}: up to date`);
  const summary = result ? singleFileSummary(result)
    : `${relative(process.cwd(), out)}: ${(statSync(out).size / 1024 / 1024).toFixed(2)} MiB in one file`;
  return { result, summary };
}

/** Builds the site into `dist`. */
export async function build({ release = false, keepNames = false, dist = DIST } = {}) {
  const t0 = Date.now();
  ensureWasmTarget();
  const bindgen = ensureWasmBindgen();

  const profile = release ? 'release' : 'wasm-release';
  const pkg = join(dist, 'pkg');
  for (const { crate, name } of WASMS) {
    // One cargo run per crate: built together, cargo would unify the core's features, and the
    // app's wasm would get the raster feature the picture module has.
    say(`== cargo build --profile ${profile} --target ${TARGET} -p ${crate}`);
    run('cargo', ['build', '--profile', profile, '--target', TARGET, '-p', crate, '--locked']);
    const wasm = join(ROOT, 'target', TARGET, profile, name + '.wasm');
    const bindgenArgs = [wasm, '--out-dir', pkg, '--target', 'web', '--no-typescript'];
    if (!keepNames) bindgenArgs.push('--remove-name-section', '--remove-producers-section');
    const pkgFiles = [join(pkg, name + '_bg.wasm'), join(pkg, name + '.js')];
    if (await step('wasm-bindgen ' + name, { inputs: [wasm, bindgen, STRIP], outputs: pkgFiles, key: bindgenArgs.slice(1).join(' ') + ' stripped' }, () => {
      say(`== wasm-bindgen ${name} ` + bindgenArgs.slice(3).join(' '));
      mkdirSync(pkg, { recursive: true });
      run(bindgen, bindgenArgs);
      const glue = join(pkg, name + '.js');
      writeFileSync(glue, stripJs(readFileSync(glue, 'utf8'), glue));
    })) { /* ran */ } else say(`== wasm-bindgen ${name}: up to date`);
  }

  const site = join(ROOT, 'site');
  for (const src of listFiles(site)) {
    const out = join(dist, relative(site, src));
    const js = src.endsWith('.js');
    await step('copy ' + relative(site, src), { inputs: js ? [src, STRIP] : [src], outputs: [out], key: js ? out + ' stripped' : out }, () => {
      mkdirSync(dirname(out), { recursive: true });
      if (js) writeFileSync(out, stripJs(readFileSync(src, 'utf8'), src));
      else copyFileSync(src, out);
    });
  }

  await copyReveal(dist);

  // The conventions' statement the page's conventions view links to, from the one document.
  const doc = join(ROOT, 'docs', 'conventions.md');
  const statement = join(dist, 'conventions.html');
  await step('conventions.html', { inputs: [doc, join(ROOT, 'scripts', 'markdown.mjs')], outputs: [statement], key: statement }, async () => {
    const { page } = await import('./markdown.mjs');
    writeFileSync(statement, page(readFileSync(doc, 'utf8'), "Hypercam's conventions"));
  });

  say('== cargo build --release -p hypercam-core --bin hypercam');
  run('cargo', ['build', '--release', '--locked', '-p', 'hypercam-core', '--bin', 'hypercam']);
  const cli = join(ROOT, 'target', 'release', process.platform === 'win32' ? 'hypercam.exe' : 'hypercam');
  const fallback = join(dist, 'fallback.png');
  const renderArgs = ['render', '', '-o', fallback, '--size', '1280x640'];
  if (!(await step('fallback', { inputs: [cli], outputs: [fallback], key: renderArgs.join(' ') }, () => {
    say(`== hypercam render '' -o dist/fallback.png --size 1280x640`);
    run(cli, renderArgs);
  }))) say('== fallback.png: up to date');

  // Not the single file (written below, for file://; an earlier build's may be here already).
  const toCompress = listFiles(dist).filter((f) => COMPRESSED.test(f) && f !== join(dist, SINGLE_FILE));
  let compressed = 0;
  await Promise.all(toCompress.map((f) => step('compress ' + relative(dist, f), { inputs: [f], outputs: [f + '.br', f + '.gz'] }, async () => {
    await compress(f);
    compressed++;
  })));
  say(compressed ? `== compressed ${compressed} file(s) (brotli 11, gzip 9)` : '== compression: up to date');

  const single = await buildSingleFile(dist);

  const table = sizes(dist);
  say('\n' + table.text);
  say(single.summary);
  say(`\nbuilt ${relative(process.cwd(), dist) || '.'}/ in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  return table;
}

function parseArgs(argv) {
  const opts = {};
  for (const a of argv) {
    if (a === '--release') opts.release = true;
    else if (a === '--keep-names') opts.keepNames = true;
    else if (a === '--quiet') quiet = true;
    else if (a.startsWith('--dist=')) opts.dist = resolve(a.slice(7));
    else throw new Error(`build.mjs: unknown argument ${a} (--release, --keep-names, --dist=DIR, --quiet)`);
  }
  return opts;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  try {
    await build(parseArgs(process.argv.slice(2)));
  } catch (e) {
    console.error(`build: ${e.message}`);
    process.exit(1);
  }
}
