// The camera-matrices lesson: the probe traced from the world to NDC, checked against our own
// computation from the view and projection matrices the page reports; V·M is the identity;
// WebGPU's depth is (z + 1)/2 of the lecture's; the NDC view replaces the hypersphere.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, lessonRegistry, set, settle, state } from '../support/helpers.mjs';

const lesson = lessonRegistry().find((l) => l.name === 'matrices');

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});


/** rows (4x4) times a column vector. */
const mul = (m, v) => m.map((row) => row.reduce((s, x, i) => s + x * v[i], 0));
const matmul = (a, b) => a.map((row) => b[0].map((_, j) => row.reduce((s, x, k) => s + x * b[k][j], 0)));

/** Our own trace of world point p: clip = P·V·p, NDC = clip / w. */
function expectedNdc(report, p) {
  const clip = mul(report.projection, mul(report.view, [...p, 1]));
  return { clip, ndc: clip.slice(0, 3).map((x) => x / clip[3]) };
}

const close = (got, want, eps, what) =>
  got.forEach((x, i) => assert.ok(Math.abs(x - want[i]) <= eps, `${what}[${i}]: ${x} vs ${want[i]} (±${eps})`));

test('the lesson opens with the probe inside the frustum, in the NDC view instead of the hypersphere', async () => {
  const page = await browser.newPage(lesson.state);
  await settle(page);
  assert.deepEqual(page.consoleErrors, []);
  assert.equal(await page.evaluate(() => window.hypercam.notice()), '');
  const s = await state(page);
  assert.ok(s.matrices, 'state().matrices');
  assert.equal(s.matrices.probe.inside, true);
  const { ndc } = expectedNdc(s, s.matrices.probe.world);
  close(s.matrices.probe.ndc, ndc, 1e-12, 'ndc');
  const views = (await page.evaluate(() => window.hypercam.layout())).views;
  assert.ok(views.ndc && views.ndc.w > 100, `layout().views: ${JSON.stringify(views)}`);
  assert.equal(views.hypersphere, undefined);
  assert.ok(views.world && views.camera);
  // The panel shows the report's numbers: V·M as the identity.
  const rows = await page.evaluate(() => window.hypercam.numbers());
  const product = rows.find(([label]) => label.startsWith('V·M'));
  assert.ok(product, `numbers(): ${JSON.stringify(rows.map((r) => r[0]))}`);
  const entries = product[1].trim().split(/\s+/).map(Number);
  assert.deepEqual(entries, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  await page.close();
});

test('moving the probe moves its NDC as P·V·p / w predicts; the depths agree; V·M is the identity', async () => {
  const page = await browser.newPage(lesson.state);
  await settle(page);
  const before = await state(page);
  for (const p of [[0.5, -0.25, 1], [-1.5, 0.75, -0.5], [3, 0.5, 4], [-3.2, 1.8, 2.2]]) {
    await set(page, `${lesson.state}&probe=${p.join(',')}`);
    const s = await state(page);
    assert.deepEqual(s.matrices.probe.world, p);
    const { clip, ndc } = expectedNdc(s, p);
    close(s.matrices.probe.clip, clip, 1e-12, `clip of ${p}`);
    close(s.matrices.probe.ndc, ndc, 1e-12, `ndc of ${p}`);
    assert.notDeepEqual(s.matrices.probe.ndc, before.matrices.probe.ndc);
    // The lecture's depth in [−1, 1] and WebGPU's in [0, 1]: (z + 1)/2.
    assert.ok(Math.abs(s.matrices.probe.depth_zero_one - (ndc[2] + 1) / 2) < 1e-12, `${s.matrices.probe.depth_zero_one} vs ${ndc[2]}`);
    const inside = clip.slice(0, 3).every((x) => Math.abs(x) <= clip[3]);
    assert.equal(s.matrices.probe.inside, inside, `inside for ${p}`);
    // The product of the view matrix and the camera's world transform is the identity.
    const vm = matmul(s.view, s.matrices.camera_to_world);
    vm.forEach((row, i) => row.forEach((x, j) => assert.ok(Math.abs(x - (i === j ? 1 : 0)) < 1e-12, `V·M[${i}][${j}] = ${x}`)));
    s.matrices.view_times_world.forEach((row, i) =>
      row.forEach((x, j) => assert.ok(Math.abs(x - (i === j ? 1 : 0)) < 1e-12, `view_times_world[${i}][${j}] = ${x}`)),
    );
    assert.ok(s.matrices.max_deviation < 1e-12);
  }
  // The two key states of the lesson: beside the field of view, and nearer than the near plane.
  await set(page, `${lesson.state}&probe=3,0.5,4`);
  assert.equal((await state(page)).matrices.probe.outside, 'outside the field of view');
  await set(page, `${lesson.state}&probe=-3.2,1.8,2.2`);
  assert.equal((await state(page)).matrices.probe.outside, 'nearer than the near plane');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('behind the eye the probe has no NDC (null, not NaN); the lens changes the NDC as predicted', async () => {
  const page = await browser.newPage(lesson.state);
  await settle(page);
  const eye = (await state(page)).eye;
  // A point behind the camera: beyond the eye, on the far side from the target.
  const behind = eye.map((x) => 1.5 * x);
  await set(page, `${lesson.state}&probe=${behind.join(',')}`);
  let s = await state(page);
  assert.ok(s.matrices.probe.w < 0, `w = ${s.matrices.probe.w}`);
  assert.equal(s.matrices.probe.ndc, null);
  assert.equal(s.matrices.probe.depth_zero_one, null);
  assert.equal(s.matrices.probe.outside, 'behind the eye (w ≤ 0)');
  // A narrower fov magnifies: NDC x and y grow by tan(25°)/tan(15°), depth stays.
  await set(page, `${lesson.state}&probe=0.5,0.5,0`);
  const wide = (await state(page)).matrices.probe.ndc;
  await set(page, `${lesson.state.replace('fov=50', 'fov=30')}&probe=0.5,0.5,0`);
  s = await state(page);
  const k = Math.tan((25 * Math.PI) / 180) / Math.tan((15 * Math.PI) / 180);
  close(s.matrices.probe.ndc, [wide[0] * k, wide[1] * k, wide[2]], 1e-12, 'narrow ndc');
  close(s.matrices.probe.ndc, expectedNdc(s, [0.5, 0.5, 0]).ndc, 1e-12, 'narrow ndc vs P·V·p');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a drag in the NDC view changes nothing; a drag in the world view still turns the camera', async () => {
  const page = await browser.newPage(lesson.state);
  await settle(page);
  const start = await page.evaluate(() => window.hypercam.canonical());
  const { views } = await page.evaluate(() => window.hypercam.layout());
  const drag = async (v, button = 'left') => {
    const [cx, cy] = [v.x + v.w / 2, v.y + v.h * 0.6];
    await page.mouse.move(cx, cy);
    await page.mouse.down({ button });
    await page.mouse.move(cx + 60, cy + 20, { steps: 6 });
    await page.mouse.up({ button });
    await settle(page);
  };
  await drag(views.ndc);
  await drag(views.ndc, 'right');
  assert.equal(await page.evaluate(() => window.hypercam.canonical()), start);
  await drag(views.world);
  const turned = await state(page);
  assert.notEqual(turned.state, start);
  assert.equal(turned.lesson, 'matrices');
  assert.ok(turned.matrices && turned.matrices.max_deviation < 1e-12);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
