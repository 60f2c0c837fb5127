// The arcball lesson: a drag in the world view is held in the state as p0 (the press) and p1
// (now), in ball coordinates; the rotation is about p0 × p1 by twice the arc between the
// lifted points; a closed loop back to the press point restores q exactly; the next press
// folds the drag into q; the ball overlay is drawn where layout() says the ball is.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { CLI, cliJson, launch, layout, pixelAt, settle, state } from '../support/helpers.mjs';

const OPENING = 'lesson=arcball&q=0.9,0.1,0.3,0.1';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const maxDiff = (a, b) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));
/** Shoemake's lift of a ball point (x, y): onto the front of the unit sphere, or its rim. */
const lift = ([x, y]) => {
  const n2 = x * x + y * y;
  if (n2 <= 1) return [x, y, Math.sqrt(1 - n2)];
  const n = Math.sqrt(n2);
  return [x / n, y / n, 0];
};
const arcDeg = (a, b) => {
  const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return (Math.atan2(Math.hypot(...c), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) * 180) / Math.PI;
};
/** theme::KEY_A and KEY_B: the p0 and p1 markers. */
const P0_COLOUR = [0x1b, 0x9e, 0x77];
const P1_COLOUR = [0xd9, 0x5f, 0x02];
const TOLERANCE = 24;
/** Pointer positions are whole CSS px in Chromium's events: go there, and say where that is. */
const pixel = ([x, y]) => [Math.round(x), Math.round(y)];
/**
 * Between ball coordinates (centre 0, radius 1, y up) and page pixels for the page's ball:
 * `at` goes to the whole pixel the pointer can be at, `ball` comes back from a pixel.
 */
const ballPixels = ({ center: [cx, cy], radius: r }) => ({
  at: ([x, y]) => pixel([cx + x * r, cy - y * r]),
  ball: ([x, y]) => [(x - cx) / r, (cy - y) / r],
});
const assertColour = (rgb, expected, what) =>
  assert.ok(rgb.every((c, i) => Math.abs(c - expected[i]) <= TOLERANCE), `${what}: rgb(${rgb}), expected rgb(${expected}) ±${TOLERANCE}`);

test('the arcball lesson opens without console errors, its ball overlay on the world view', async () => {
  const page = await browser.newPage(OPENING);
  await settle(page);
  const s = await state(page);
  assert.equal(s.lesson, 'arcball');
  assert.equal(s.arcball, undefined, 'no drag yet');
  const { views, arcball } = await layout(page);
  assert.deepEqual(views.ball, views.world, 'the overlay lies on the world view');
  assert.deepEqual(arcball.center, [views.ball.x + views.ball.w / 2, views.ball.y + views.ball.h / 2]);
  assert.equal(arcball.radius, Math.min(views.ball.w, views.ball.h) / 2);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a real drag shows p0 and p1 in state(), turns by twice the arc, and is drawn under the pointer', async () => {
  const page = await browser.newPage(OPENING);
  await settle(page);
  const start = await state(page);
  const { arcball } = await layout(page);
  const { at, ball } = ballPixels(arcball);
  const [a, b] = [ball(at([-0.3, 0.2])), ball(at([0.35, -0.1]))];
  await page.mouse.move(...at(a));
  await page.mouse.down();
  await page.mouse.move(...at(b), { steps: 10 });
  await settle(page);
  const s = await state(page);
  assert.ok(s.arcball, 'state() has the arcball object while dragging');
  assert.deepEqual((await layout(page)).arcball, arcball, 'the ball stays put while dragging');
  assert.ok(maxDiff(s.arcball.p0, a) < 1e-6 && maxDiff(s.arcball.p1, b) < 1e-6, `p0 ${s.arcball.p0}, p1 ${s.arcball.p1} vs ${a}, ${b}`);
  // The rotation is twice the arc between the lifted points (computed here from p0, p1).
  const arc = arcDeg(lift(s.arcball.p0), lift(s.arcball.p1));
  assert.ok(Math.abs(s.arcball.arc_deg - arc) < 1e-9, `arc ${s.arcball.arc_deg} vs ${arc}`);
  assert.ok(Math.abs(s.arcball.rotation.angle_deg - 2 * arc) < 1e-9, `turned ${s.arcball.rotation.angle_deg}°, twice the arc is ${2 * arc}°`);
  // The state's q stays q0 during the drag; the camera's q is the dragged one.
  assert.ok(maxDiff(s.arcball.q0, start.q) < 1e-15);
  assert.deepEqual(s.arcball.q, s.q);
  assert.ok(maxDiff(s.q, start.q) > 0.05);
  const canonical = await page.evaluate(() => window.hypercam.canonical());
  assert.match(canonical, /&p0=[^&]+&p1=/);
  // The page and the CLI agree on the dragged orientation of that state.
  const expected = cliJson('inspect', canonical);
  assert.ok(maxDiff(s.q, expected.q) < 1e-12, `page ${s.q}, CLI ${expected.q}`);
  // The overlay draws p0 under the press and p1 under the pointer.
  assertColour(await pixelAt(page, ...at(a)), P0_COLOUR, 'p0 at the press point');
  assertColour(await pixelAt(page, ...at(b)), P1_COLOUR, 'p1 at the pointer');

  // Released: the drag stays shown.
  await page.mouse.up();
  await settle(page);
  const released = await state(page);
  assert.deepEqual(released.arcball.p1, s.arcball.p1);
  assert.deepEqual(released.q, s.q);
  // The next press folds it into q and starts a new p0.
  await page.mouse.move(...at([0.1, 0.1]));
  await page.mouse.down();
  await settle(page);
  const next = await state(page);
  assert.ok(maxDiff(next.arcball.q0, released.q) < 1e-12, `folded q0 ${next.arcball.q0} vs ${released.q}`);
  assert.ok(maxDiff(next.q, released.q) < 1e-12, 'a press alone does not turn');
  assert.deepEqual(next.arcball.p0, next.arcball.p1);
  await page.mouse.up();
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a closed loop drag that returns to its start returns q to its start', async () => {
  const page = await browser.newPage(OPENING);
  await settle(page);
  const start = await state(page);
  const { arcball } = await layout(page);
  const { at } = ballPixels(arcball);
  const press = [0.15, -0.2];
  await page.mouse.move(...at(press));
  await page.mouse.down();
  let far = 0;
  for (const p of [[0.6, 0.1], [0.2, 0.7], [-0.5, 0.3], [-0.9, -0.8], [0.3, -0.6], press]) {
    await page.mouse.move(...at(p), { steps: 6 });
    await settle(page);
    const s = await state(page);
    far = Math.max(far, maxDiff(s.q, start.q));
  }
  assert.ok(far > 0.2, `the loop turned the camera by at most ${far} in q`);
  const back = await state(page);
  await page.mouse.up();
  await settle(page);
  const released = await state(page);
  for (const [what, s] of [['back at the press point', back], ['after the release', released]]) {
    assert.ok(maxDiff(s.q, start.q) <= 1e-12, `${what}: q ${s.q} vs ${start.q}`);
    assert.deepEqual(s.arcball.p1, s.arcball.p0);
  }
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
