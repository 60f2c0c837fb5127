// @ts-check
// A state given to the page is honoured whole: a `trail=` in the URL or in set() stays in the
// state (canonical(), state(), the hash) and is drawn, as `hypercam render` draws the same
// string, while the page's own live trail (the path of a drag) stays out of the hash
// (decision 20).
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { cliJson, cliPng as render, decodePng, launch, layout, settle, state } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

/**
 * The camera's path, oldest first: turns of 110° about an axis that goes 270° round the
 * vertical, a ring round the middle of the hypersphere view (not along an axis drawn there).
 */
const PATH = Array.from({ length: 19 }, (_, i) => {
  const half = (110 * Math.PI) / 360;
  const phi = (i * 15 * Math.PI) / 180;
  const axis = [Math.cos(phi), 0.3, Math.sin(phi)];
  const s = Math.sin(half) / Math.hypot(...axis);
  return [Math.cos(half), axis[0] * s, axis[1] * s, axis[2] * s];
});
const TRAIL = PATH.map((q) => q.join(',')).join(';');
const Q = PATH[PATH.length - 1].join(',');
/** The state with the trail, as typed, and the same without it. */
const GIVEN = `q=${Q}&trail=${TRAIL}&fov=50`;
const BARE = `q=${Q}&fov=50`;
/** The canonical form, as the CLI prints it. */
const CANONICAL = cliJson('inspect', GIVEN).state;

/** `hypercam render STATE --size 1280x720`, as bytes. */
const cliPng = (s) => render(s, ['--size', '1280x720']);

/** The page's png() at 1280x720, as a Buffer. */
async function pagePng(page) {
  return Buffer.from(await page.evaluate(async () => Array.from(await window.hypercam.png({ width: 1280, height: 720 }))));
}

/** The hypersphere view as the page draws it (a screenshot of its rectangle), decoded. */
async function sphereView(page) {
  await settle(page);
  const v = (await layout(page)).views.hypersphere;
  return decodePng(await page.screenshot({ clip: { x: v.x, y: v.y, width: v.w, height: v.h } }));
}

/** How many pixels of two pictures of one size differ by more than 48/255 in a channel. */
function differing(a, b) {
  assert.deepEqual([a.width, a.height], [b.width, b.height]);
  let n = 0;
  for (let i = 0; i < a.data.length; i += a.channels) {
    if ([0, 1, 2].some((c) => Math.abs(a.data[i + c] - b.data[i + c]) > 48)) n++;
  }
  return n;
}

test('the CLI draws the trail of the state used here (so the page must too)', () => {
  assert.match(CANONICAL, /&trail=/);
  assert.ok(!cliPng(GIVEN).equals(cliPng(BARE)), 'the trail is in the picture');
});

test('a trail in the URL stays in the state and the hash, and is drawn as the CLI draws it', async () => {
  const page = await browser.newPage(GIVEN);
  await settle(page);
  assert.equal(await page.evaluate(() => window.hypercam.canonical()), CANONICAL);
  assert.equal((await state(page)).state, CANONICAL);
  await page.waitForFunction((c) => decodeURIComponent(location.hash.slice(1)) === c, CANONICAL);
  // The picture of the state drawn is the CLI's picture of the string given.
  assert.ok((await pagePng(page)).equals(cliPng(GIVEN)), 'png() is hypercam render of the given string, trail and all');
  // And the views draw it: the hypersphere view differs from that of the same state without it.
  const drawn = await sphereView(page);
  const bare = await browser.newPage(BARE);
  const without = await sphereView(bare);
  await bare.close();
  const n = differing(drawn, without);
  assert.ok(n > 100, `the trail is drawn on the hypersphere (${n} pixels differ from the state without it)`);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a trail given to set() is kept and drawn; a drag keeps it, and its own live trail stays out of the hash', async () => {
  const page = await browser.newPage(BARE);
  const before = await sphereView(page);
  const report = await page.evaluate((s) => window.hypercam.set(s), GIVEN);
  assert.equal(report.state, CANONICAL, 'set() resolves with the report of the state given, trail and all');
  assert.equal(await page.evaluate(() => window.hypercam.canonical()), CANONICAL);
  assert.ok((await pagePng(page)).equals(cliPng(GIVEN)));
  const n = differing(await sphereView(page), before);
  assert.ok(n > 100, `set()'s trail is drawn (${n} pixels changed)`);

  // A drag turns the camera: the given trail stays as it was, the path of the drag is drawn
  // but not written into the state or the hash.
  const { world } = (await layout(page)).views;
  const c = { x: world.x + world.w / 2, y: world.y + world.h / 2 };
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(c.x + 12 * i, c.y + 4 * i);
  await page.mouse.up();
  await settle(page);
  const dragged = await page.evaluate(() => window.hypercam.canonical());
  assert.notEqual(dragged, CANONICAL, 'the drag turned the camera');
  const trailOf = (s) => (/(?:^|&)trail=([^&]*)/.exec(s) || [])[1];
  assert.equal(trailOf(dragged), trailOf(CANONICAL), 'the given trail, and only it, is in the state');
  await page.waitForFunction((s) => decodeURIComponent(location.hash.slice(1)) === s, dragged);
  assert.ok((await pagePng(page)).equals(cliPng(dragged)), 'png() is still the CLI\'s picture of the state');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
