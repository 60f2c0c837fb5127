// Dragging with the mouse: the arcball's geometry (Shoemake: a drag from the centre by d
// turns by twice the arc angle, 2·asin(d/r)) and the hypersphere point following q.
// Everything is measured from layout(), in CSS px, not from widget deltas.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, pixelAt, qconj, qmul, rotationAngleDeg, rotationAxis, settle } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const api = (page, fn, arg) => page.evaluate(fn, arg);
const state = (page) => api(page, () => window.hypercam.state());
const layout = (page) => api(page, () => window.hypercam.layout());

/** theme::Q, the colour of q's point on the hypersphere. */
const Q_COLOUR = [0xe6, 0x55, 0x0d];
/** Per channel: the pixel at the marker's centre is its fill; this allows for blending. */
const COLOUR_TOLERANCE = 24;

const assertColour = (rgb, expected, what) =>
  assert.ok(rgb.every((c, i) => Math.abs(c - expected[i]) <= COLOUR_TOLERANCE), `${what}: rgb(${rgb}) is not q's colour rgb(${expected}) (±${COLOUR_TOLERANCE})`);

test('a drag by half the radius turns the camera 60° about its vertical axis; back to the start restores q', async () => {
  const page = await browser.newPage('q=0.9,0.1,0.3,0.2');
  await settle(page);
  const start = await state(page);
  const { arcball } = await layout(page);
  assert.ok(arcball && arcball.radius > 20, `layout().arcball: ${JSON.stringify(arcball)}`);
  const [cx, cy] = arcball.center;
  const d = 0.5 * arcball.radius;

  const historyLength = await page.evaluate(() => history.length);
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + d, cy, { steps: 8 });
  await settle(page);
  const turned = await state(page);

  const expected = (2 * Math.asin(0.5) * 180) / Math.PI; // 60°
  const angle = rotationAngleDeg(start.q, turned.q);
  assert.ok(Math.abs(angle - expected) <= 0.02 * expected, `turned ${angle}°, expected ${expected}° (±2%)`);
  // The relative rotation q' q⁻¹ (world frame) turns about the camera's vertical axis: the
  // second column of the rotation matrix before the drag (rows), up to sign.
  const axis = rotationAxis(qmul(turned.q, qconj(start.q)));
  const up = start.rotation.map((row) => row[1]);
  const cos = Math.abs(axis.reduce((s, a, i) => s + a * up[i], 0));
  const off = (Math.acos(Math.min(1, cos)) * 180) / Math.PI;
  assert.ok(off < 1.5, `the axis ${axis} is ${off}° off the camera's vertical axis ${up}`);

  // The URL follows while dragging (the canonical state: without the live trail), replacing
  // its entry rather than adding one.
  await page.waitForFunction(() => location.hash === '#' + window.hypercam.canonical() && location.hash.startsWith('#q='), null, { timeout: 5000 });
  assert.equal(await page.evaluate(() => history.length), historyLength);

  // Back to the press point, still holding the button: the start exactly (no hysteresis).
  await page.mouse.move(cx, cy, { steps: 8 });
  await settle(page);
  const back = await state(page);
  await page.mouse.up();
  await settle(page);
  const released = await state(page);
  for (const [what, s] of [['back at the start', back], ['after the release', released]]) {
    const diff = Math.max(...s.q.map((v, i) => Math.abs(v - start.q[i])));
    assert.ok(diff <= 1e-4, `${what}: q ${s.q} differs from ${start.q} by ${diff}`);
  }
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('while dragging, q’s point on the hypersphere moves and keeps q’s colour', async () => {
  const page = await browser.newPage('');
  await settle(page);
  const before = await layout(page);
  assert.ok(before.q_point, 'layout().q_point is null');
  assertColour(await pixelAt(page, ...before.q_point), Q_COLOUR, `before the drag, at ${before.q_point}`);

  const [cx, cy] = before.arcball.center;
  const r = before.arcball.radius;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 0.4 * r, cy - 0.3 * r, { steps: 8 });
  await settle(page);
  const during = await layout(page);
  assert.ok(during.q_point, 'layout().q_point is null while dragging');
  const moved = Math.hypot(during.q_point[0] - before.q_point[0], during.q_point[1] - before.q_point[1]);
  assert.ok(moved > 5, `q's point moved only ${moved} px`);
  assertColour(await pixelAt(page, ...during.q_point), Q_COLOUR, `while dragging, at ${during.q_point}`);
  await page.mouse.up();
  await settle(page);
  const after = await layout(page);
  assertColour(await pixelAt(page, ...after.q_point), Q_COLOUR, `after the drag, at ${after.q_point}`);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
