// @ts-check
// dist/hypercam.html, the app in one file, opened from file:// with the network taken away:
// the file alone in an empty folder (no pkg/, no app.js next to it), every request that is not
// a file: URL aborted and recorded (context.route), host names resolving nowhere. Every lesson
// draws, the URL hash and window.hypercam work, a deck folder embeds it (a plain page and the
// reveal.js deck with its plugin: postMessage between null origins), its CSP sees no
// violation, and without WebGL it shows the inlined fallback picture. Each check would catch
// a request to pkg/ or any other file (the first test proves the net catches them).
import assert from 'node:assert/strict';
import { copyFileSync, cpSync, existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { after, before, describe, test } from 'node:test';
import { WASMS } from '../../../scripts/single-file.mjs';
import { DIST, NO_WEBGL_FLAGS, cliJson, cliPng, lessonRegistry, settle, startChromium, watch } from '../support/helpers.mjs';

/** The file under test; HYPERCAM_SINGLE_FILE=PATH tests another (e.g. a broken one, to see the tests fail). */
const SINGLE = process.env.HYPERCAM_SINGLE_FILE || join(DIST, 'hypercam.html');
if (!existsSync(SINGLE)) throw new Error(`${SINGLE} is missing: npm run build writes it (or node scripts/single-file.mjs)`);
const LESSONS = lessonRegistry();
/** Nothing resolves: a request that got past the route would fail, not reach the network. */
const OFFLINE_FLAGS = ['--host-resolver-rules=MAP * ~NOTFOUND'];

const dirs = [];
/** A fresh temp folder with `files` ({ name: content or a path to copy }); returns its path. */
function folder(files) {
  const dir = mkdtempSync(join(tmpdir(), 'hypercam-offline-'));
  dirs.push(dir);
  for (const [name, v] of Object.entries(files)) {
    if (v.startsWith('/')) copyFileSync(v, join(dir, name));
    else writeFileSync(join(dir, name), v);
  }
  return dir;
}
const fileUrl = (path, hash = '') => pathToFileURL(path).href + (hash ? '#' + hash : '');
const noHash = (url) => url.replace(/#.*$/, '');

/**
 * Chromium (a fresh profile) with every non-file request aborted and recorded in `blocked`.
 * `open(url)` opens a page recording console errors, requests (page.requests) and CSP
 * violations (window.__violations).
 */
async function offlineBrowser(flags = []) {
  const { context, userDataDir } = await startChromium([...OFFLINE_FLAGS, ...flags]);
  dirs.push(userDataDir);
  /** @type {string[]} */
  const blocked = [];
  await context.route('**', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:')) return route.continue();
    blocked.push(url);
    return route.abort('internetdisconnected');
  });
  const open = async (url) => {
    const page = watch(await context.newPage());
    await page.addInitScript(() => {
      window.__violations = [];
      document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`));
    });
    await page.goto(url);
    return page;
  };
  return { context, blocked, open, close: () => context.close().catch(() => {}) };
}

/** The requests of a page that are not one of the `allowed` files (a hash does not count). */
const outside = (page, allowed) => page.requests.filter((u) => !allowed.includes(noHash(u)));

/**
 * Waits for the first frame of the app in `target` (a page or a frame): `hypercam.ready`, which
 * rejects with the page's message when the app cannot load or start (so a test fails with it).
 */
async function drawn(target, timeout = 60_000) {
  await target.waitForFunction(() => !!window.hypercam, null, { timeout, polling: 50 });
  await target.evaluate(() => window.hypercam.ready);
}

/** The page's frame whose URL passes `test`, once it is there. */
async function frameOf(page, test, what, timeout = 30_000) {
  const t0 = Date.now();
  for (;;) {
    const frame = page.frames().find((f) => test(f.url()));
    if (frame) return frame;
    if (Date.now() - t0 > timeout) throw new Error(`no frame of ${what}; the frames: ${page.frames().map((f) => f.url()).join(' ')}`);
    await page.waitForTimeout(50);
  }
}

after(() => {
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
});

describe('hypercam.html from file://, offline', () => {
  let b;
  let dir;
  let url;
  before(async () => {
    b = await offlineBrowser();
    dir = folder({ 'hypercam.html': SINGLE });
    url = fileUrl(join(dir, 'hypercam.html'));
  });
  after(async () => {
    await b?.close();
  });

  test('the net catches a request to pkg/ and to another host (the checks below can fail)', async () => {
    const control = join(dir, 'control.html');
    writeFileSync(control, `<!doctype html><meta charset="utf-8"><title>control</title>
<script type="module" src="pkg/hypercam_web.js"></script><img src="http://example.com/x.png" alt="">`);
    const page = await b.open(fileUrl(control));
    await page.waitForLoadState('load');
    assert.deepEqual(outside(page, [fileUrl(control)]), [fileUrl(join(dir, 'pkg', 'hypercam_web.js')), 'http://example.com/x.png']);
    assert.ok(b.blocked.includes('http://example.com/x.png'), 'the route aborts other hosts');
    assert.ok(page.consoleErrors.length > 0, 'the missing module is a console error');
    await page.close();
    b.blocked.length = 0;
  });

  for (const lesson of LESSONS) {
    test(`lesson ${lesson.name}: drawn from hypercam.html#STATE, with no request outside the file`, async (t) => {
      const page = await b.open(`${url}#${lesson.state}`);
      await drawn(page);
      await settle(page);
      const s = await page.evaluate(() => window.hypercam.state());
      assert.equal(s.lesson, lesson.name);
      const expected = cliJson('inspect', lesson.state);
      assert.equal(s.state, expected.state);
      s.q.forEach((x, i) => assert.ok(Math.abs(x - expected.q[i]) < 1e-12, `q[${i}]: ${x} vs ${expected.q[i]}`));
      assert.equal(await page.evaluate(() => window.hypercam.notice()), '');
      assert.deepEqual(page.consoleErrors, []);
      assert.deepEqual(await page.evaluate(() => window.__violations), []);
      assert.deepEqual(outside(page, [url]), []);
      assert.deepEqual(b.blocked, []);
      t.diagnostic(`first frame ${Math.round(await page.evaluate(() => window.hypercam.firstFrameMs))} ms after navigation`);
      await page.close();
    });
  }

  test('the hash follows hypercam.set(), a new hash sets the state, and window.hypercam answers', async () => {
    const euler = LESSONS.find((l) => l.name === 'euler');
    const polar = LESSONS.find((l) => l.name === 'polar');
    const page = await b.open(`${url}#${euler.state}`);
    await drawn(page);
    const report = await page.evaluate((s) => window.hypercam.set(s), polar.state);
    assert.equal(report.lesson, 'polar');
    const canonical = await page.evaluate(() => window.hypercam.canonical());
    await page.waitForFunction((c) => decodeURIComponent(location.hash.slice(1)) === c, canonical, { timeout: 5_000 });
    // The user's navigation: the state follows the hash.
    await page.evaluate((s) => { location.hash = s; }, euler.state);
    await page.waitForFunction(() => window.hypercam.state().lesson === 'euler', null, { timeout: 10_000 });
    const api = await page.evaluate(() => ({
      frames: window.hypercam.frames(),
      numbers: window.hypercam.numbers(),
      world: window.hypercam.layout().views.world,
      wasm: window.hypercam.wasmBytes(),
      paused: window.hypercam.paused(),
      href: document.getElementById('open-full').getAttribute('href'),
    }));
    assert.ok(api.frames > 0);
    assert.ok(Array.isArray(api.numbers) && api.numbers.length > 0, 'the numbers panel has rows');
    assert.ok(api.world.w > 0 && api.world.h > 0, 'the world view is laid out');
    assert.ok(api.wasm > 0);
    assert.equal(api.paused, null);
    assert.equal(api.href, 'hypercam.html', 'the way out to the full app is the file itself');
    // A bad state is refused, as on the served site.
    await assert.rejects(page.evaluate(() => window.hypercam.set('q=nope')));
    // The picture and the share overlay work offline too (the overlay says the link is a file).
    const png = await page.evaluate(async () => Array.from((await window.hypercam.png({ width: 64, height: 36 })).subarray(0, 24)));
    assert.deepEqual(png.slice(0, 4), [0x89, 0x50, 0x4e, 0x47], 'a PNG');
    assert.deepEqual([png.slice(16, 20), png.slice(20, 24)].map((b) => b.reduce((v, x) => v * 256 + x, 0)), [64, 36]);
    const w = api.world;
    await page.mouse.click(w.x + w.w / 2, w.y + 30);
    await page.keyboard.press('l');
    await page.waitForFunction(() => !document.getElementById('share').hidden);
    const note = await page.evaluate(() => document.getElementById('share-note').textContent);
    assert.match(note, /a file on this computer/);
    assert.deepEqual(page.consoleErrors, []);
    assert.deepEqual(outside(page, [url]), []);
    assert.deepEqual(b.blocked, []);
    await page.close();
  });

  test('an exercise offline: the card poses it from the inlined exercise module and answer() marks it as hypercam check does', async () => {
    const state = 'ex=quat&seed=3';
    const { exercise } = cliJson('inspect', state);
    const page = await b.open(`${url}#${state}`);
    await drawn(page);
    await page.waitForFunction((q) => document.getElementById('exercise-question').textContent === q, exercise.question, { timeout: 30_000 });
    const verdict = await page.evaluate((a) => window.hypercam.answer(a), exercise.answer);
    assert.equal(verdict.correct, true, verdict.message);
    assert.equal(await page.evaluate(() => document.getElementById('exercise-answer').textContent), `The answer: ${exercise.answer}`);
    const wrong = await page.evaluate(() => window.hypercam.answer('q=1,0,0,0'));
    assert.equal(wrong.correct, false);
    // Its picture, with the card below the views, is the CLI's: both inlined modules at work.
    const { bytes, canonical } = await page.evaluate(async () => ({ bytes: Array.from(await window.hypercam.png({ width: 480, height: 270 })), canonical: window.hypercam.canonical() }));
    assert.ok(cliPng(canonical, ['--size', '480x270']).equals(Buffer.from(bytes)), `hypercam render '${canonical}' --size 480x270`);
    assert.deepEqual(page.consoleErrors, []);
    assert.deepEqual(await page.evaluate(() => window.__violations), []);
    assert.deepEqual(outside(page, [url]), [], 'the exercise module is in the file');
    assert.deepEqual(b.blocked, []);
    await page.close();
  });

  test('the conventions view offline: its code from the inlined conventions module, the CLI\'s', async () => {
    const state = 'q=0.9,0.1,0.3,-0.2&conv=colmap&panel=open';
    const page = await b.open(`${url}#${state}`);
    await drawn(page);
    await page.waitForFunction(() => window.hypercam.layout().said['conv-snippet'], null, { timeout: 30_000 });
    const said = await page.evaluate(() => window.hypercam.layout().said['conv-snippet']);
    assert.equal(said, cliJson('inspect', state).convention.snippet);
    assert.deepEqual(page.consoleErrors, []);
    assert.deepEqual(await page.evaluate(() => window.__violations), []);
    assert.deepEqual(outside(page, [url]), [], 'the conventions module is in the file');
    assert.deepEqual(b.blocked, []);
    await page.close();
  });

  test('its CSP: hashes, no \'self\', nothing to connect to, no violation (and one when it is broken)', async () => {
    const page = await b.open(`${url}#lesson=doublecover&q=0.5,0.5,0.5,0.5&panel=closed`);
    await drawn(page);
    await settle(page);
    const csp = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') || '');
    assert.match(csp, /default-src 'none'/);
    assert.match(csp, /script-src 'sha256-[A-Za-z0-9+/]+=*' 'wasm-unsafe-eval'/);
    assert.match(csp, /style-src 'sha256-/);
    assert.match(csp, /require-trusted-types-for 'script'/);
    assert.doesNotMatch(csp, /'self'|'unsafe-inline'|connect-src/);
    assert.deepEqual(await page.evaluate(() => window.__violations), []);
    assert.equal(WASMS.length, 4, 'the app, the picture, exercise and conventions modules');
    assert.equal(await page.evaluate(() => document.scripts.length), 1 + WASMS.length, 'one inline module and the data block of each wasm module');
    // The policy refuses what the file does not do, and the listener hears it.
    const refused = await page.evaluate(() => fetch('pkg/hypercam_web_bg.wasm').then(() => 'fetched', (e) => e.name));
    assert.equal(refused, 'TypeError');
    assert.ok((await page.evaluate(() => window.__violations)).some((v) => v.startsWith('connect-src')), 'a refused fetch is a violation');
    assert.deepEqual(outside(page, [url]), []);
    await page.close();
  });

  test('a deck folder: <iframe src="hypercam.html#STATE"> shows the app in that state, and it answers messages', async () => {
    const slerp = LESSONS.find((l) => l.name === 'slerp');
    const arcball = LESSONS.find((l) => l.name === 'arcball');
    const deck = folder({
      'hypercam.html': SINGLE,
      'index.html': `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>deck</title><link rel="icon" href="data:,"></head>
<body><iframe src="hypercam.html#${slerp.state.replaceAll('&', '&amp;')}&amp;panel=none" width="800" height="450" title="Hypercam"></iframe>
<script>window.received = []; addEventListener('message', (e) => { try { const m = JSON.parse(e.data); if (m.namespace === 'hypercam') received.push(m); } catch {} });</script></body></html>`,
    });
    const index = fileUrl(join(deck, 'index.html'));
    const app = fileUrl(join(deck, 'hypercam.html'));
    const page = await b.open(index);
    const frame = await frameOf(page, (u) => u.startsWith(app), 'hypercam.html');
    await drawn(frame);
    assert.equal(await frame.evaluate(() => window.hypercam.canonical()), cliJson('inspect', `${slerp.state}&panel=none`).state);
    assert.equal(await frame.evaluate(() => window.parent !== window && window.origin), 'null', 'file:// origins are opaque');
    // The app said it is ready, and answers a set by message from the (null-origin) parent.
    await page.waitForFunction(() => received.some((m) => m.eventName === 'ready'));
    await page.evaluate((s) => document.querySelector('iframe').contentWindow.postMessage(JSON.stringify({ namespace: 'hypercam', method: 'set', args: [s], id: 7 }), '*'), arcball.state);
    await page.waitForFunction(() => received.some((m) => m.eventName === 'callback' && m.id === 7), null, { timeout: 10_000 });
    const reply = await page.evaluate(() => received.find((m) => m.id === 7));
    assert.equal(reply.error, undefined);
    assert.equal(reply.result, await frame.evaluate(() => window.hypercam.canonical()));
    assert.equal((await frame.evaluate(() => window.hypercam.state())).lesson, 'arcball');
    assert.deepEqual(page.consoleErrors, []);
    assert.deepEqual(outside(page, [index, app]), []);
    assert.deepEqual(b.blocked, []);
    await page.close();
  });

  test('dist/ on a stick: the reveal.js deck from file:// embeds hypercam.html, fragments drive it (hypercam-reveal.js)', async () => {
    // The deck, its plugin and the single file as the build leaves them in dist/ (without the
    // served app: no index.html, app.js or pkg/ beside them).
    const root = folder({ 'hypercam.html': SINGLE, 'hypercam-reveal.js': join(DIST, 'hypercam-reveal.js'), 'favicon.svg': join(DIST, 'favicon.svg') });
    cpSync(join(DIST, 'deck'), join(root, 'deck'), { recursive: true, filter: (src) => !/\.(br|gz)$/.test(src) });
    const deckHtml = join(root, 'deck', 'index.html');
    // The deck names the served app; from file:// deck.js points its iframes at the single file.
    assert.ok(readFileSync(deckHtml, 'utf8').includes('data-src="../index.html#'));
    const euler = LESSONS.find((l) => l.name === 'euler');
    const slide = 1 + LESSONS.indexOf(euler);
    const page = await b.open(`${fileUrl(deckHtml)}#/${slide}`);
    await page.waitForFunction(() => window.Reveal && Reveal.isReady());
    const app = fileUrl(join(root, 'hypercam.html'));
    const frame = await frameOf(page, (u) => u.startsWith(app) && u.includes('lesson=euler'), 'hypercam.html#lesson=euler');
    await drawn(frame);
    assert.equal(await frame.evaluate(() => window.hypercam.canonical()), cliJson('inspect', `${euler.state}&panel=none`).state);
    // The first fragment's state reaches the app (the plugin hears its 'ready' and sends it)...
    const key = euler.key_states[1];
    await page.evaluate(() => Reveal.next());
    const wanted = cliJson('inspect', `${key.state}&panel=none`).state;
    await frame.waitForFunction((w) => window.hypercam.canonical() === w, wanted, { timeout: 15_000 });
    // ... and the plugin's state() gets the app's answer.
    const report = await page.evaluate(() => Reveal.getPlugin('hypercam').state(document.querySelector('section.present iframe')));
    assert.equal(report.state, wanted);
    // The deck's keys still go to the deck from inside the app (reveal's postMessage API).
    await frame.focus('#hypercam-canvas');
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => Reveal.getIndices().f === 1, null, { timeout: 10_000 });
    assert.deepEqual(page.consoleErrors, []);
    assert.deepEqual(await page.evaluate(() => window.__violations), []);
    // The deck's own files (reveal, the plugin, its icon), and the app only as the single file.
    const deckFiles = ['hypercam-reveal.js', 'favicon.svg'].map((f) => fileUrl(join(root, f)));
    for (const u of outside(page, [app, ...deckFiles])) assert.ok(u.startsWith(fileUrl(join(root, 'deck')) + '/'), `a request outside the deck folder: ${u}`);
    assert.ok(!page.requests.some((u) => /\/pkg\/|\/index\.html#|app\.js$/.test(u)), 'nothing of the served app is loaded');
    assert.deepEqual(b.blocked, []);
    await page.close();
  });
});

describe('hypercam.html without WebGL', () => {
  let b;
  before(async () => {
    b = await offlineBrowser(NO_WEBGL_FLAGS);
  });
  after(async () => {
    await b?.close();
  });

  test('the explanation and the inlined fallback picture, offline', async () => {
    const dir = folder({ 'hypercam.html': SINGLE });
    const url = fileUrl(join(dir, 'hypercam.html'));
    const page = await b.open(`${url}#q=0,0,1,0`);
    await page.waitForSelector('#nowebgl', { state: 'visible', timeout: 30_000 });
    await page.waitForFunction(() => /** @type {HTMLImageElement} */ (document.getElementById('fallback')).complete);
    const shown = await page.evaluate(() => {
      const img = /** @type {HTMLImageElement} */ (document.getElementById('fallback'));
      return {
        webgl2: !!document.createElement('canvas').getContext('webgl2'),
        src: img.src.slice(0, 22),
        width: img.naturalWidth,
        box: img.getBoundingClientRect().width,
        state: document.getElementById('nowebgl-state').textContent,
      };
    });
    assert.equal(shown.webgl2, false, 'this browser should have no WebGL2');
    assert.equal(shown.src, 'data:image/png;base64,');
    assert.equal(shown.width, 1280, 'the picture decoded');
    assert.ok(shown.box > 0, 'the picture is shown');
    assert.match(shown.state, /q=0,0,1,0/);
    assert.match(await page.evaluate(() => window.hypercam.ready.then(() => 'resolved', (e) => e.message)), /WebGL2 is not available/);
    assert.deepEqual(page.consoleErrors, []);
    assert.deepEqual(await page.evaluate(() => window.__violations), []);
    assert.deepEqual(outside(page, [url]), []);
    assert.deepEqual(b.blocked, []);
    await page.close();
  });
});
