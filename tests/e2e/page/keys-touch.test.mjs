// The keyboard and two fingers: with the picture focused, Shift+arrows, Q/E, + and −, R and ?
// do what the keys list says, a slide deck's keys do nothing to the camera; on a touch screen
// a pinch changes the distance and a twist rolls the camera, both from the gesture's start,
// one finger still turns it and still scrolls the panel.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { focusedPage, launch, layout, qconj, qmul, ready, rotationAngleDeg, rotationAxis, set, settle, state } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch({ hasTouch: true });
});
after(async () => {
  await browser?.close();
});

const close = (a, b, eps, what) => a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) <= eps, `${what}[${i}]: ${x} vs ${b[i]} (${JSON.stringify(a)})`));
const deg = Math.PI / 180;
/** rot(axis, angle) as [w, x, y, z]. */
const rot = ([x, y, z], a) => [Math.cos(a / 2), x * Math.sin(a / 2), y * Math.sin(a / 2), z * Math.sin(a / 2)];

async function press(page, key) {
  await page.keyboard.press(key);
  await settle(page);
  return state(page);
}

test('keys turn the camera about its own axes in 15° steps, move it and put it back', async () => {
  const page = await focusedPage(browser, '');
  const q0 = (await state(page)).q;
  // Shift+← turns about the camera's own up axis: at the start that is world Y.
  let s = await press(page, 'Shift+ArrowLeft');
  close(s.q, qmul(q0, rot([0, 1, 0], 15 * deg)), 1e-12, 'Shift+ArrowLeft');
  // Q rolls about the camera's line of sight, in its own frame: q · rot(z, 15°).
  const q1 = s.q;
  s = await press(page, 'q');
  close(s.q, qmul(q1, rot([0, 0, 1], 15 * deg)), 1e-12, 'Q');
  s = await press(page, 'e');
  close(s.q, q1, 1e-12, 'E undoes Q');
  s = await press(page, 'Shift+ArrowUp');
  close(s.q, qmul(q1, rot([1, 0, 0], 15 * deg)), 1e-12, 'Shift+ArrowUp');
  assert.equal((await press(page, '+')).distance, 4);
  assert.equal((await press(page, '-')).distance, 5);
  // The keys a deck steps with do nothing to the camera.
  const held = (await state(page)).q;
  for (const key of ['ArrowRight', 'ArrowLeft', 'ArrowDown', 'PageDown', 'Space', 'n', 'p', 'Home', 'End']) {
    close((await press(page, key)).q, held, 0, key);
  }
  s = await press(page, 'r');
  close(s.q, [1, 0, 0, 0], 1e-15, 'R');
  assert.equal(s.distance, 5);
  // ? lists the keys, and again hides them.
  assert.equal((await layout(page)).buttons.keys, undefined);
  await press(page, 'Shift+Slash');
  const keys = (await layout(page)).buttons.keys;
  assert.ok(keys && keys.w > 100 && keys.h > 100, `the keys list: ${JSON.stringify(keys)}`);
  await press(page, 'Shift+Slash');
  assert.equal((await layout(page)).buttons.keys, undefined);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('keys change the polar model\'s radius and keep its model', async () => {
  const page = await focusedPage(browser, 'model=polar&polar=30,20,6');
  const s = await press(page, '+');
  assert.equal(s.model, 'polar');
  assert.equal(s.distance, 4.8);
  assert.equal(s.state, 'model=polar&polar=30,20,4.8');
  await page.close();
});

/** Sends a CDP touch event and waits for the frame that draws it (one frame per input). */
async function touchEvent(page, cdp, type, touchPoints) {
  const before = await page.evaluate(() => window.hypercam.frames());
  await cdp.send('Input.dispatchTouchEvent', { type, touchPoints });
  await page.waitForFunction((n) => window.hypercam.frames() >= n + 1, before, { timeout: 10_000, polling: 20 });
  await settle(page);
}

/**
 * The state once `done(state)` holds, or the last one read after `ms`: CDP's touch events reach
 * the page asynchronously, and on a loaded machine the two frames `touchEvent` waits for can be
 * drawn before the event is handled. The assertions after it still decide.
 */
async function stateWhen(page, done, ms = 5000) {
  const end = Date.now() + ms;
  let s = await state(page);
  while (!done(s) && Date.now() < end) {
    await new Promise((r) => setTimeout(r, 50));
    s = await state(page);
  }
  return s;
}

/** CDP touch points at page px. */
const points = (...ps) => ps.map(([x, y], id) => ({ x, y, id, radiusX: 1, radiusY: 1, force: 1 }));

test('pinch changes the distance and twist rolls the camera, from the gesture\'s start', async () => {
  const page = await browser.newPage('q=0.9,0.1,0.3,0.2');
  await settle(page);
  const cdp = await page.context().newCDPSession(page);
  const touch = (type, ps) => touchEvent(page, cdp, type, ps);
  const w = (await layout(page)).views.world;
  const [cx, cy] = [w.x + w.w / 2, w.y + w.h / 2];
  const before = await state(page);
  await touch('touchStart', points([cx - 50, cy], [cx + 50, cy]));
  // Spread to twice the distance: the camera comes to half the distance, and turns not.
  await touch('touchMove', points([cx - 100, cy], [cx + 100, cy]));
  let s = await stateWhen(page, (x) => Math.abs(x.distance - before.distance / 2) < 1e-6);
  assert.ok(Math.abs(s.distance - before.distance / 2) < 1e-6, `pinch: ${s.distance}`);
  assert.ok(rotationAngleDeg(s.q, before.q) < 1e-4, 'a pinch does not turn');
  // A quarter turn clockwise on the screen at the start's spread: a roll by 90° about the
  // line of sight (the camera's own z), and the distance back.
  await touch('touchMove', points([cx, cy - 50], [cx, cy + 50]));
  s = await stateWhen(page, (x) => Math.abs(rotationAngleDeg(x.q, before.q) - 90) < 0.05);
  assert.ok(Math.abs(s.distance - before.distance) < 1e-6);
  const r = qmul(qconj(before.q), s.q); // the turn in the camera's own frame
  assert.ok(Math.abs(rotationAngleDeg(s.q, before.q) - 90) < 0.05, `twist: ${rotationAngleDeg(s.q, before.q)}°`);
  close(rotationAxis(r[0] < 0 ? r.map((x) => -x) : r), [0, 0, 1], 1e-3, 'the roll axis (camera frame)');
  // Back where it started: the camera is back.
  await touch('touchMove', points([cx - 50, cy], [cx + 50, cy]));
  s = await stateWhen(page, (x) => rotationAngleDeg(x.q, before.q) < 1e-3);
  assert.ok(rotationAngleDeg(s.q, before.q) < 1e-3 && Math.abs(s.distance - before.distance) < 1e-6);
  await touch('touchEnd', []);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('one finger turns the camera in the views and scrolls the panel', async () => {
  const page = await browser.newPage('lesson=euler&model=euler&euler=30,-90,0');
  await settle(page);
  const cdp = await page.context().newCDPSession(page);
  const touch = (type, ps) => touchEvent(page, cdp, type, ps);
  const l = await layout(page);
  const w = l.views.world;
  const before = await state(page);
  const [x, y] = [w.x + w.w / 2, w.y + w.h / 2];
  await touch('touchStart', points([x, y]));
  for (let i = 1; i <= 5; i++) await touch('touchMove', points([x + 12 * i, y]));
  await touch('touchEnd', []);
  assert.ok(rotationAngleDeg((await state(page)).q, before.q) > 5, 'one finger turns the camera');
  // In the side panel, a swipe up scrolls it: the lesson's button moves up with the text.
  await set(page, 'lesson=euler&model=euler&euler=30,-90,0');
  await settle(page);
  const button = (await layout(page)).buttons['lesson-start'];
  assert.ok(button, 'the lesson panel shows its Start button');
  const [px, py] = [button.x + 150, Math.min(button.y + 200, 650)];
  await touch('touchStart', points([px, py]));
  for (let i = 1; i <= 6; i++) await touch('touchMove', points([px, py - 25 * i]));
  await touch('touchEnd', []);
  const moved = (await layout(page)).buttons['lesson-start'];
  assert.ok(!moved || moved.y < button.y - 50, `the panel scrolled: ${button.y} → ${moved && moved.y}`);
  await page.close();
});
