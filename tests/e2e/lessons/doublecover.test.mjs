// Lesson doublecover: a turn of 360° about world Y takes q to −q (the same camera: the same
// view matrix), 720° brings it back, the report's arc on S³ is half the turn, and the Play
// button advances `turn` in the state by real time.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, rotationAngleDeg, set, settle, state } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const OPEN = 'lesson=doublecover&q=0.5,0.5,0.5,0.5';
const close = (a, b, eps, what) =>
  a.flat().forEach((x, i) => assert.ok(Math.abs(x - b.flat()[i]) <= eps, `${what}[${i}]: ${x} vs ${b.flat()[i]}`));

test('a full turn gives −q with the same view matrix, two turns give q back', async () => {
  const page = await browser.newPage(OPEN);
  await settle(page);
  const start = await state(page);
  assert.deepEqual(start.doublecover.q0, start.q);

  await set(page, `${OPEN}&turn=360`);
  const full = await state(page);
  assert.deepEqual(full.q, start.q.map((x) => -x), 'q = −q₀ exactly');
  close(full.view, start.view, 1e-12, 'view');
  assert.equal(full.doublecover.s3_travelled_deg, 180);
  assert.equal(full.doublecover.s3_arc_deg, 180, 'the antipode, 180° away on S³');
  assert.equal(full.doublecover.rotation_deg, 0, 'and no rotation at all');

  await set(page, `${OPEN}&turn=720`);
  const back = await state(page);
  assert.deepEqual(back.q, start.q, 'q₀ again');
  assert.equal(back.doublecover.s3_travelled_deg, 360);
  assert.equal(back.doublecover.s3_arc_deg, 0);

  // Both camera insets are on the page.
  const { views } = await page.evaluate(() => window.hypercam.layout());
  assert.ok(views.camera && views['camera-minus'], JSON.stringify(views));
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('the arc on S³ is half the turn', async () => {
  const page = await browser.newPage(OPEN);
  for (const turn of [30, 90, 200, 300]) {
    await set(page, `${OPEN}&turn=${turn}`);
    const { doublecover: d, q } = await state(page);
    assert.equal(d.turn_deg, turn);
    assert.equal(d.s3_travelled_deg, turn / 2);
    assert.ok(Math.abs(d.s3_arc_deg - turn / 2) < 1e-9, `${turn}: arc ${d.s3_arc_deg}`);
    // The arc is the angle between the points: acos(q₀·q).
    const dot = d.q0.reduce((s, x, i) => s + x * q[i], 0);
    assert.ok(Math.abs((Math.acos(dot) * 180) / Math.PI - turn / 2) < 1e-6);
  }
  await page.close();
});

test('Play advances the turn in the state; Pause stops it', async () => {
  const page = await browser.newPage(OPEN);
  await settle(page);
  const { buttons } = await page.evaluate(() => window.hypercam.layout());
  const b = buttons['play-turn'];
  assert.ok(b, `layout().buttons: ${JSON.stringify(buttons)}`);
  await page.mouse.click(b.x + b.w / 2, b.y + b.h / 2);
  await page.waitForFunction(() => window.hypercam.state().doublecover.turn_deg > 20, null, { timeout: 10_000, polling: 100 });
  const playing = await state(page);
  assert.ok(playing.state.includes('turn='), playing.state);
  // The URL is the frame: it opens on the same turn.
  assert.equal(playing.doublecover.turn_deg, Number(/turn=([0-9.e-]+)/.exec(playing.state)[1]));
  // Pause (the same button), then the turn stays put.
  const now = (await page.evaluate(() => window.hypercam.layout())).buttons['play-turn'];
  await page.mouse.click(now.x + now.w / 2, now.y + now.h / 2);
  await settle(page);
  const paused = (await state(page)).doublecover.turn_deg;
  await page.waitForTimeout(300);
  assert.equal((await state(page)).doublecover.turn_deg, paused);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('dragging the camera folds the turn into q', async () => {
  const page = await browser.newPage(`${OPEN}&turn=200`);
  await settle(page);
  const before = await state(page);
  const { arcball } = await page.evaluate(() => window.hypercam.layout());
  const [cx, cy] = arcball.center;
  // Press and release without moving: the orientation is kept, the turn is now in q.
  await page.mouse.move(cx, cy - 20);
  await page.mouse.down();
  await page.mouse.move(cx + 1, cy - 20, { steps: 2 });
  await page.mouse.up();
  await settle(page);
  const after = await state(page);
  assert.ok(!after.state.includes('turn='), after.state);
  assert.equal(after.doublecover.turn_deg, 0);
  assert.ok(rotationAngleDeg(before.q, after.q) < 2, `the camera jumped by ${rotationAngleDeg(before.q, after.q)}°`);
  assert.deepEqual(after.doublecover.q0, after.q);
  await page.close();
});
