// Lesson euler at gimbal lock: the first and third sliders give the same motion, and the
// replay turns the camera about the lost axis the report names (by quaternions), which no
// change of the angles can do.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, qconj, qmul, rotationAngleDeg, rotationAxis, set, settle, state } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const LOCK = 'lesson=euler&model=euler&euler=30,-90,0';

test('at lock, +10° on the first angle is the same motion as ±10° on the third', async () => {
  const page = await browser.newPage(LOCK);
  await settle(page);
  const lock = await state(page);
  assert.equal(lock.euler.dof, 2);
  await set(page, 'lesson=euler&model=euler&euler=40,-90,0');
  const first = await state(page);
  // The combination the core names: only a1 + σ a3 counts, so a3 = σ·10° does what a1 = +10° does.
  await set(page, 'lesson=euler&model=euler&euler=30,-90,10');
  const plus = await state(page);
  await set(page, 'lesson=euler&model=euler&euler=30,-90,-10');
  const minus = await state(page);
  const same = [plus, minus].filter((s) => rotationAngleDeg(s.q, first.q) < 1e-9);
  assert.equal(same.length, 1, `exactly one sign of the third angle matches: ${rotationAngleDeg(plus.q, first.q)}°, ${rotationAngleDeg(minus.q, first.q)}°`);
  assert.ok(rotationAngleDeg(first.q, lock.q) > 9.99, 'and it is a real motion');
  await page.close();
});

test('the replay turns the camera about the reported lost axis', async () => {
  const page = await browser.newPage(LOCK);
  await settle(page);
  const lock = await state(page);
  const lost = lock.euler.lost_axis;
  assert.ok(Array.isArray(lost), `lost axis: ${lost}`);
  // Perpendicular to what the three angles can do: the Jacobian's columns are the world axes
  // of the rotations; at lock col0 ∥ col2, so lost ⟂ the camera's change for every slider.
  await set(page, `${LOCK}&replay=0.25`);
  const mid = await state(page);
  assert.deepEqual(mid.replay.axis, lost);
  const r = qmul(mid.q, qconj(lock.q));
  const axis = rotationAxis(r);
  const cos = Math.abs(axis.reduce((s, a, i) => s + a * lost[i], 0));
  assert.ok(cos > 1 - 1e-9, `turned about ${axis}, lost axis ${lost}`);
  assert.ok(Math.abs(rotationAngleDeg(lock.q, mid.q) - mid.replay.angle_deg) < 1e-6);
  // And the Euler angles it needs are far from the lock's, though the camera moved a little.
  await set(page, `${LOCK}&replay=0.02`);
  const step = await state(page);
  const moved = rotationAngleDeg(lock.q, step.q);
  const jump = Math.max(...step.replay.euler_deg.map((d, i) => Math.abs(d - lock.euler.deg[i])));
  assert.ok(moved < 5 && jump > 30, `camera moved ${moved}°, angles jumped ${jump}°`);
  await page.close();
});

test('the Replay button animates replay and returns to the start', async () => {
  const page = await browser.newPage(LOCK);
  await settle(page);
  const b = (await page.evaluate(() => window.hypercam.layout())).buttons.replay;
  assert.ok(b);
  await page.mouse.click(b.x + b.w / 2, b.y + b.h / 2);
  await page.waitForFunction(() => window.hypercam.state().replay.s > 0.05, null, { timeout: 10_000, polling: 50 });
  // A single run: back at s = 0 (and the state of the lock) after about 4 s of the page's time.
  // The player steps at most 0.1 s a frame, so that is 40 frames or more, however long a frame
  // takes on a busy machine: the wait is for the run's end, the bound only against a hang.
  await page.waitForFunction(() => window.hypercam.state().replay.s === 0, null, { timeout: 120_000, polling: 100 });
  assert.equal((await state(page)).state, LOCK);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
