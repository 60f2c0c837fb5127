// One frame per input (issue 12): a drag draws at most 1.1 frames per pointer move, and
// nothing is drawn when nothing happens. Frames are counted where the browser sees them: a
// task that issued WebGL draw calls (gl-frames.mjs), not what the app says it did. Each move
// is waited out until the page is quiet, so a frame a move asks for after itself is counted
// with it. Counts, not times: the test does not depend on the machine's speed.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, layout, lessonRegistry, rotationAngleDeg, settle, state } from '../support/helpers.mjs';
import { countGlFrames, dragInSteps, glCounts, untilQuiet } from '../support/gl-frames.mjs';

/** The bound of issue 12. */
const FRAMES_PER_MOVE = 1.1;
const MOVES = 20;
/** The bounds of issue 20, per drag frame of the free camera: every call on the WebGL2 context
 * (from about 1,500), and the bytes the app itself uploads (egui's own aside). */
const GL_CALLS_PER_FRAME = 700;
const APP_UPLOAD_PER_FRAME = 64 * 1024;

let browser;
before(async () => {
  browser = await launch();
  await browser.context.addInitScript(countGlFrames);
});
after(async () => {
  await browser?.close();
});

/** A page at `hash`, drawn and quiet. */
async function quietPage(hash) {
  const page = await browser.newPage(hash);
  await settle(page);
  await untilQuiet(page);
  return page;
}

const opening = (name) => lessonRegistry().find((l) => l.name === name).state;

// The double cover's panel had a grid whose column widths changed with the numbers: egui then
// asks for a second frame to lay it out again (0.6 extra frames per move before its values
// got a fixed column width).
for (const [name, hash] of [['the free camera', 'q=0.9,0.1,0.3,0.2'], ['the slerp lesson', opening('slerp')], ['the double-cover lesson', opening('doublecover')]]) {
  test(`${name}: a drag of ${MOVES} moves in the world view draws at most ${FRAMES_PER_MOVE} frames per move and turns the camera`, async () => {
    const page = await quietPage(hash);
    const snapshot = async () => ({ passes: await page.evaluate(() => window.hypercam.frames()), q: (await state(page)).q });
    // Half a circle: the arcball's turn depends on the drag's ends only, and they differ.
    const drag = await dragInSteps(page, (await layout(page)).views.world, MOVES, { snapshot, arc: 0.5 });
    assert.ok(drag.frames >= MOVES, `every move is drawn: ${drag.frames} frames for ${MOVES} moves`);
    assert.ok(drag.frames <= FRAMES_PER_MOVE * MOVES, `${drag.frames} frames for ${MOVES} moves (${(drag.frames / MOVES).toFixed(2)} per move)`);
    const passes = drag.end.passes - drag.start.passes;
    assert.ok(passes <= FRAMES_PER_MOVE * MOVES, `${passes} ui passes for ${MOVES} moves`);
    assert.ok(rotationAngleDeg(drag.start.q, drag.end.q) > 5, `the drag turned the camera: ${drag.start.q} → ${drag.end.q}`);
    await page.close();
  });
}

// Counts of calls, not times. What makes them: all the views' scenes are two draws of one
// vertex format in one render pass (each primitive names its view), and the views side by
// side are copied into egui's pass by one callback (gpu/renderer.rs, gpu/atlas.rs). The free
// camera has three views; the double cover and the arcball four (two insets; the ball over
// the world), the most a lesson has.
for (const [name, hash] of [['the free camera', 'q=0.9,0.1,0.3,0.2'], ['the double cover', 'lesson=doublecover'], ['the arcball', 'lesson=arcball']]) {
  test(`${name}: a drag frame makes at most ${GL_CALLS_PER_FRAME} WebGL calls and uploads at most ${APP_UPLOAD_PER_FRAME / 1024} KiB of the app's own`, async () => {
    const page = await quietPage(hash);
    const drag = await dragInSteps(page, (await layout(page)).views.world, MOVES, { arc: 0.5 });
    const per = (n) => n / drag.frames;
    assert.ok(drag.frames >= MOVES, `${drag.frames} frames`);
    assert.ok(per(drag.calls) <= GL_CALLS_PER_FRAME, `${per(drag.calls).toFixed(0)} WebGL calls per drag frame`);
    assert.ok(per(drag.appUploadBytes) <= APP_UPLOAD_PER_FRAME, `the app uploads ${(per(drag.appUploadBytes) / 1024).toFixed(1)} KiB per drag frame`);
    // The counts see both sides: egui uploads its meshes every frame, and the app its views.
    assert.ok(per(drag.eguiUploadBytes) > 0 && per(drag.appUploadBytes) > 0, `egui ${drag.eguiUploadBytes} B, app ${drag.appUploadBytes} B`);
    await page.close();
  });
}

test('idle: no frame in 2 s, and a frame after a state given through the page, then none again', async () => {
  const page = await quietPage('');
  const count = async () => (await glCounts(page)).frames;
  const f0 = await count();
  await page.waitForTimeout(2000);
  assert.equal(await count(), f0, 'frames while nothing happened');

  await page.evaluate(() => window.hypercam.set('q=0.8,0.2,0.5,0.26'));
  await untilQuiet(page);
  const f1 = await count();
  assert.ok(f1 > f0 && f1 - f0 <= 3, `a given state is drawn (and caught up at most twice): ${f1 - f0} frames`);
  assert.deepEqual((await state(page)).q.map((x) => Math.round(x * 100) / 100), [0.8, 0.2, 0.5, 0.26].map((x) => Math.round(x / Math.hypot(0.8, 0.2, 0.5, 0.26) * 100) / 100));
  await page.waitForTimeout(1000);
  assert.equal(await count(), f1, 'frames after the state was drawn');
  await page.close();
});

test('a hover over a button still fades in and shows its tooltip: requests made during a pass are served', async () => {
  const page = await quietPage('');
  const { buttons } = await layout(page);
  const button = buttons['save-picture'];
  assert.ok(button, `layout().buttons: ${JSON.stringify(buttons)}`);
  const f0 = (await glCounts(page)).frames;
  await page.mouse.move(button.x + button.w / 2, button.y + button.h / 2);
  // egui's tooltip comes after a delay, asked for during the hover's pass: it must be drawn
  // with no further input.
  await page.waitForTimeout(1500);
  await untilQuiet(page);
  const frames = (await glCounts(page)).frames - f0;
  assert.ok(frames >= 2, `the hover and its delayed tooltip or fade were drawn: ${frames} frame(s)`);
  await page.close();
});

test('a frame that changes no view only copies their pictures (a hover in the panel); a drag draws them again', async () => {
  const page = await quietPage('');
  const { buttons, views } = await layout(page);
  const shown = Object.keys(views).length;
  const perFrame = (a, b) => (b.arrayDraws - a.arrayDraws) / Math.max(1, b.frames - a.frames);
  // A hover: egui draws the button's highlight and its tooltip, the views are as they were.
  const c0 = await glCounts(page);
  await page.mouse.move(buttons['save-picture'].x + 5, buttons['save-picture'].y + 5);
  await page.waitForTimeout(1500);
  await untilQuiet(page);
  const c1 = await glCounts(page);
  assert.ok(c1.frames > c0.frames, 'the hover was drawn');
  assert.equal(perFrame(c0, c1), shown, `one blit per view per frame and no scene drawn (${shown} views)`);
  // A drag changes every view: the scenes are drawn again (one or two draws per view, in the
  // one pass they share) besides the blits.
  const drag = await dragInSteps(page, views.world, 5, { arc: 0.25 });
  const c2 = await glCounts(page);
  assert.ok(drag.frames >= 5);
  assert.ok(perFrame(c1, c2) > shown, `${perFrame(c1, c2).toFixed(1)} of the app's draws per frame while dragging`);
  await page.close();
});
