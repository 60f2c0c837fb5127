// The page in headless Chromium (WebGL2 on SwiftShader): it loads cleanly and same-origin,
// the URL hash is the state, window.hypercam's set()/state()/numbers() agree, and a panic
// is shown in the page.
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { after, before, test } from 'node:test';
import { CLI, cliJson, launch, settle } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

/** Numbers within `eps`, recursing through arrays and objects. */
function assertClose(actual, expected, eps, path = '') {
  if (typeof expected === 'number' && typeof actual === 'number') {
    assert.ok(Math.abs(actual - expected) <= eps, `${path}: ${actual} vs ${expected} (difference ${actual - expected}, allowed ${eps})`);
  } else if (Array.isArray(expected)) {
    assert.ok(Array.isArray(actual), `${path}: expected an array, got ${JSON.stringify(actual)}`);
    assert.equal(actual.length, expected.length, `${path}: length`);
    expected.forEach((e, i) => assertClose(actual[i], e, eps, `${path}[${i}]`));
  } else if (expected && typeof expected === 'object') {
    assert.ok(actual && typeof actual === 'object', `${path}: expected an object, got ${JSON.stringify(actual)}`);
    assert.deepEqual(Object.keys(actual).sort(), Object.keys(expected).sort(), `${path}: keys`);
    for (const k of Object.keys(expected)) assertClose(actual[k], expected[k], eps, `${path}.${k}`);
  } else {
    assert.deepEqual(actual, expected, path);
  }
}

test('loads with no console errors, only same-origin requests, and hypercam.ready resolves', async () => {
  const page = await browser.newPage('');
  await settle(page);
  const info = await page.evaluate(() => ({
    frames: window.hypercam.frames(),
    firstFrameMs: window.hypercam.firstFrameMs,
    loadingHidden: document.getElementById('loading').hidden,
    canvasVisible: document.getElementById('hypercam-canvas').getBoundingClientRect().width > 0,
    state: window.hypercam.state().state,
  }));
  assert.ok(info.frames > 0);
  assert.ok(info.firstFrameMs > 0);
  assert.ok(info.loadingHidden, 'the loading indicator is gone after the first frame');
  assert.ok(info.canvasVisible);
  assert.equal(info.state, '', 'no hash: the default state');
  assert.deepEqual(page.consoleErrors, []);
  assert.ok(page.requests.length > 0);
  for (const url of page.requests) assert.ok(url.startsWith(browser.origin + '/'), `request to another origin: ${url}`);
  await page.close();
});

test('the URL hash sets the state; state() is the CLI inspect report', async () => {
  const page = await browser.newPage('q=0,0,1,0');
  const report = await page.evaluate(() => window.hypercam.state());
  assert.equal(report.state, 'q=0,0,1,0');
  assert.deepEqual(report.q, [0, 0, 1, 0]);
  assert.equal(await page.evaluate(() => window.hypercam.notice()), '');

  // The same JSON as `hypercam inspect` (native vs wasm maths may differ in the last bits).
  if (!existsSync(CLI)) assert.fail('target/release/hypercam is missing: npm run build makes it');
  const state = 'q=0.9,0.1,0.3,0.2&fov=50&dist=7';
  const expected = cliJson('inspect', state);
  await page.evaluate((s) => window.hypercam.set(s), state);
  assertClose(await page.evaluate(() => window.hypercam.state()), expected, 1e-12, 'state()');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a bad hash keeps the default state and the notice names the key', async () => {
  const page = await browser.newPage('q=0,0,0,0');
  const { q, state, notice } = await page.evaluate(() => ({ ...window.hypercam.state(), notice: window.hypercam.notice() }));
  assert.deepEqual(q, [1, 0, 0, 0]);
  assert.equal(state, '');
  assert.match(notice, /q:/);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a hash change sets the state; a bad one is shown and changes nothing', async () => {
  const page = await browser.newPage('');
  await page.evaluate(() => { location.hash = 'q=0,1,0,0'; });
  await page.waitForFunction(() => window.hypercam.state().state === 'q=0,1,0,0');
  assert.deepEqual(await page.evaluate(() => window.hypercam.state().q), [0, 1, 0, 0]);
  const framesBefore = await page.evaluate(() => window.hypercam.frames());
  await page.evaluate(() => { location.hash = 'fov=500'; });
  await page.waitForFunction(() => !document.getElementById('notice').hidden);
  const after = await page.evaluate(() => ({
    state: window.hypercam.state().state,
    notice: window.hypercam.notice(),
    shown: document.getElementById('notice').textContent,
  }));
  assert.equal(after.state, 'q=0,1,0,0');
  assert.match(after.notice, /fov:/);
  assert.equal(after.shown, after.notice);
  assert.ok(framesBefore > 0);
  // Back in a good state the notice goes.
  await page.evaluate(() => { location.hash = 'q=0,0,0,1'; });
  await page.waitForFunction(() => window.hypercam.state().state === 'q=0,0,0,1' && window.hypercam.notice() === '');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('set() resolves after the frame that drew it, rejects a bad state, and the hash follows', async () => {
  const page = await browser.newPage('');
  const drawn = await page.evaluate(async () => {
    const before = window.hypercam.frames();
    await window.hypercam.set('q=0.5,0.5,0.5,0.5&fov=40');
    return { framesGrew: window.hypercam.frames() > before, state: window.hypercam.state() };
  });
  assert.ok(drawn.framesGrew);
  assert.equal(drawn.state.state, 'q=0.5,0.5,0.5,0.5&fov=40');
  assert.equal(drawn.state.lens.fov_deg, 40);
  // The URL mirrors the state (replaceState, throttled: within a second), without a new entry.
  const historyLength = await page.evaluate(() => history.length);
  await page.waitForFunction(() => location.hash === '#q=0.5,0.5,0.5,0.5&fov=40', null, { timeout: 5000 });
  assert.equal(await page.evaluate(() => history.length), historyLength);

  const error = await page.evaluate(() => window.hypercam.set('q=0,0,0,0').then(() => null, (e) => e.message));
  assert.match(error, /q:/);
  await settle(page);
  assert.equal(await page.evaluate(() => window.hypercam.state().state), 'q=0.5,0.5,0.5,0.5&fov=40');
  // The layout is known after a frame, in page px inside the viewport.
  const layout = await page.evaluate(() => window.hypercam.layout());
  for (const name of ['world', 'camera', 'hypersphere']) {
    const v = layout.views[name];
    assert.ok(v && v.w > 0 && v.h > 0, `view ${name}: ${JSON.stringify(v)}`);
  }
  assert.ok(layout.arcball.radius > 0);
  assert.equal(layout.q_point.length, 2);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

/** The numbers in a text as shown ("[0.1, −0.2]", "45.15°"; U+2212 is the minus sign). */
const numbersIn = (text) => (text.replace(/\u2212/g, '-').match(/-?\d+(\.\d+)?(e-?\d+)?/g) || []).map(Number);

test('the numbers panel shows the numbers of state()', async () => {
  const page = await browser.newPage('q=0.9,0.1,0.3,0.2&fov=50');
  await settle(page);
  const { rows, report } = await page.evaluate(() => ({ rows: window.hypercam.numbers(), report: window.hypercam.state() }));
  assert.ok(Array.isArray(rows) && rows.length > 0, `numbers(): ${JSON.stringify(rows)}`);
  const shown = new Map(rows);
  const check = (label, expected, eps) => {
    assert.ok(shown.has(label), `the panel has no row "${label}" (rows: ${[...shown.keys()].join(', ')})`);
    assertClose(numbersIn(shown.get(label)), expected, eps, label);
  };
  check('q [w x y z]', report.q, 0.5e-4);
  check('|q|', [report.norm], 0.5e-6);
  check('axis', report.axis_angle.axis, 0.5e-4);
  check('angle', [report.axis_angle.angle_deg], 0.5e-2);
  check('rotation (lecture)', report.rotation.flat(), 0.5e-4);
  check('view', report.view.flat(), 0.5e-4);
  check('projection', report.projection.flat(), 0.5e-4);
  check('eye', report.eye, 0.5e-4);
  check('s of q', report.stereo, 0.5e-4);
  await page.close();
});

test('a panic shows its message in the page instead of a frozen canvas', async () => {
  const page = await browser.newPage('q=0,0,1,0');
  const pending = page.evaluate(() => {
    window.hypercam.testPanic(); // the app panics at its next frame
    return window.hypercam.set('q=0,1,0,0').then(() => 'resolved', (e) => e.message);
  });
  await page.waitForSelector('#panic', { state: 'visible', timeout: 10_000 });
  const shown = await page.evaluate(() => ({
    message: document.getElementById('panic-message').textContent,
    canvasHidden: document.getElementById('hypercam-canvas').hidden,
    loadingHidden: document.getElementById('loading').hidden,
  }));
  assert.match(shown.message, /a test panic/);
  assert.ok(shown.canvasHidden);
  assert.ok(shown.loadingHidden);
  // A set() waiting for a frame that will never come is rejected, not left hanging.
  assert.match(await pending, /panicked/);
  await page.close();
});
