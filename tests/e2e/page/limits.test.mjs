// One state string, one picture: the page keeps every value the CLI keeps (the controls never
// change a value by showing it, even outside their sliders' ranges), and refuses what the CLI
// refuses, naming the same key.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { after, before, test } from 'node:test';
import { CLI, launch, settle } from '../support/helpers.mjs';


let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

/** The CLI's verdict on a state: its canonical form, or its one-line error. */
function inspect(state) {
  try {
    return { state: JSON.parse(execFileSync(CLI, ['inspect', state], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] })).state };
  } catch (e) {
    return { error: String(e.stderr).trim() };
  }
}

// Values beyond the controls' sliders (fov 5-150, aspect 0.5-3, distance and radius 0.5-30,
// angles ±180) but within the state format's limits.
const KEPT = [
  'fov=170',
  'fov=0.5&aspect=5',
  'aspect=0.2&near=0.00001&far=100000000',
  'q=0.5,0.5,0.5,0.5&dist=100000',
  'target=100000,0,-3&dist=0.01',
  'model=polar&polar=300,45,100',
  'model=euler&euler=200,-100,400',
  'model=polar&polar=40,90,5',
];
const REFUSED = ['fov=1e-300', 'fov=179.99999999999997', 'aspect=1e300', 'near=1e-320', 'far=1e308', 'dist=1e308', 'target=1.7e308,0,0&dist=1.7e308'];

test('the page keeps every value the CLI keeps, outside the sliders\' ranges too', async () => {
  const page = await browser.newPage('');
  for (const s of KEPT) {
    const cliState = inspect(s).state;
    assert.ok(cliState !== undefined, `the CLI takes ${s}`);
    await page.evaluate((s) => { location.hash = s; }, s);
    await page.waitForFunction((c) => window.hypercam.state().state === c, cliState, { timeout: 10_000 }).catch(() => {});
    await settle(page);
    assert.equal((await page.evaluate(() => window.hypercam.state())).state, cliState, `${s}: the page draws the CLI's state`);
    // And keeps it: the hash is the same canonical string after a few frames with the panel shown.
    await page.waitForTimeout(300);
    assert.equal(await page.evaluate(() => window.hypercam.canonical()), cliState, `${s}: still`);
  }
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('the page refuses what the CLI refuses, naming the same key', async () => {
  for (const s of REFUSED) {
    const { error } = inspect(s);
    assert.ok(error, `the CLI refuses ${s}`);
    const key = error.match(/bad state: (\w+):/)[1];
    const page = await browser.newPage(s);
    await settle(page);
    const { state, notice } = await page.evaluate(() => ({ state: window.hypercam.state().state, notice: window.hypercam.notice() }));
    assert.equal(state, '', `${s}: the default state is drawn instead`);
    assert.ok(notice.includes(`${key}:`), `${s}: the notice names ${key}: ${notice}`);
    await page.close();
  }
});

test('a page wider than the GPU\'s largest texture, and one of 1x1, draw without a panic', async () => {
  for (const size of [{ width: 8200, height: 600 }, { width: 1, height: 1 }]) {
    const page = await browser.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.setViewportSize(size);
    await page.goto(`${browser.origin}/#q=0,0,1,0`);
    await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 1, null, { timeout: 30_000 });
    await settle(page);
    const seen = await page.evaluate(() => ({
      panic: document.getElementById('panic').hidden ? '' : document.getElementById('panic-message').textContent,
      width: document.querySelector('canvas').width,
      max: document.createElement('canvas').getContext('webgl2').getParameter(0x0d33), // MAX_TEXTURE_SIZE
      state: window.hypercam.state().state,
    }));
    assert.equal(seen.panic, '', `${size.width}x${size.height}`);
    assert.ok(seen.width <= seen.max, `the backing store (${seen.width} px) fits a texture (${seen.max})`);
    assert.equal(seen.state, 'q=0,0,1,0');
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('with prefers-reduced-motion the app knows it, and nothing moves by itself', async () => {
  const page = await browser.context.newPage();
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto(`${browser.origin}/#lesson=doublecover&q=0.5,0.5,0.5,0.5`);
  await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 30_000 });
  await settle(page);
  const l = await page.evaluate(() => window.hypercam.layout());
  assert.equal(l.reduced_motion, true);
  assert.ok(l.buttons['play-turn'], 'the Play button is there, paused');
  const frames = await page.evaluate(() => window.hypercam.frames());
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => window.hypercam.frames()), frames, 'no frame without input');
  assert.equal(await page.evaluate(() => window.hypercam.state().doublecover.turn_deg), 0);
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await page.waitForFunction(() => window.hypercam.layout().reduced_motion === false, null, { timeout: 10_000 });
  await page.close();
});
