// The algebra lesson in the browser: it opens from its URL without console errors; for the
// default pair q1 = 1 + i, q2 = 1 + j the two products differ and their difference is
// 2 (0, v1 × v2) (checked against our own Hamilton product); after setting a pair with
// parallel vector parts they agree; and the page's numbers are those of `hypercam inspect`.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { cliJson, launch, lessonRegistry, qmul, settle } from '../support/helpers.mjs';

const lessons = lessonRegistry();
const lesson = lessons.find((l) => l.name === 'algebra');
const inspect = (s) => cliJson('inspect', s);

const close = (a, b, eps, what) =>
  a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) <= eps, `${what}[${i}]: ${x} vs ${b[i]}`));
const cross = ([ax, ay, az], [bx, by, bz]) => [ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx];

let browser;
let page;
before(async () => {
  browser = await launch();
  page = await browser.newPage(lesson.state);
  await settle(page);
});
after(async () => {
  await browser?.close();
});

test('the algebra lesson opens from its URL without console errors', async () => {
  const state = await page.evaluate(() => window.hypercam.state());
  assert.equal(state.lesson, 'algebra');
  assert.equal(await page.evaluate(() => window.hypercam.notice()), '');
  assert.deepEqual(page.consoleErrors, []);
  assert.ok(state.algebra, 'the report has its algebra object');
});

test('for the default pair q1 q2 differs from q2 q1 by 2 (0, v1 x v2)', async () => {
  const a = (await page.evaluate(() => window.hypercam.state())).algebra;
  const q1 = a.q1.typed;
  const q2 = a.q2.typed;
  assert.deepEqual(q1, [1, 1, 0, 0], 'the default q1 = 1 + i');
  assert.deepEqual(q2, [1, 0, 1, 0], 'the default q2 = 1 + j');
  const p12 = qmul(q1, q2);
  const p21 = qmul(q2, q1);
  close(a.q1q2.value, p12, 1e-12, 'q1q2');
  close(a.q2q1.value, p21, 1e-12, 'q2q1');
  assert.ok(Math.hypot(...p12.map((x, i) => x - p21[i])) > 1, 'the products differ');
  assert.equal(a.commute, false);
  const twice = [0, ...cross(q1.slice(1), q2.slice(1)).map((x) => 2 * x)];
  close(a.difference, p12.map((x, i) => x - p21[i]), 1e-12, 'difference');
  close(a.twice_cross, twice, 1e-12, '2(0, v1 x v2)');
  close(a.difference, twice, 1e-12, 'difference = 2(0, v1 x v2)');
  // The corrected table entry.
  const kj = a.table.find((c) => c.row === 'k' && c.col === 'j');
  assert.equal(kj.value, '−i');
  assert.equal(kj.corrected, true);
});

test('the page reports the numbers of hypercam inspect', async () => {
  const state = await page.evaluate(() => window.hypercam.state());
  const want = inspect(lesson.state).algebra;
  const got = state.algebra;
  for (const key of ['q1q2', 'q2q1']) {
    close(got[key].value, want[key].value, 1e-12, key);
    assert.deepEqual(got[key].formulas, want[key].formulas);
  }
  close(got.composition.world, want.composition.world, 1e-12, 'world');
  close(got.composition.local, want.composition.local, 1e-12, 'local');
  assert.equal(got.matrix.typed.is_rotation, false, 'the matrix of 1 + i is not a rotation');
  assert.equal(got.matrix.normalized.is_rotation, true);
  assert.ok(Math.abs(got.matrix.typed.det - want.matrix.typed.det) < 1e-12);
});

test('after setting a pair with parallel vector parts the two products agree', async () => {
  const s = `${lesson.state}&q1=2,0.5,-1,1.5&q2=-1,-1,2,-3`;
  await page.evaluate((s) => window.hypercam.set(s), s);
  await settle(page);
  const a = (await page.evaluate(() => window.hypercam.state())).algebra;
  assert.deepEqual(a.q1.typed, [2, 0.5, -1, 1.5], 'kept as typed, not normalized');
  assert.equal(a.commute, true);
  close(a.q1q2.value, a.q2q1.value, 1e-12, 'q1q2 = q2q1');
  close(a.q1q2.value, qmul(a.q1.typed, a.q2.typed), 1e-12, 'q1q2');
  close(a.difference, [0, 0, 0, 0], 1e-12, 'difference');
  const want = inspect(s).algebra;
  close(a.q1q2.value, want.q1q2.value, 1e-12, 'q1q2 vs inspect');
  assert.deepEqual(page.consoleErrors, []);
});
