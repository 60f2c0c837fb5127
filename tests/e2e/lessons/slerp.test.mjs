// Lesson slerp: the naive lerp's norm at t = 0.5 is below 1 (cos(θ/2) for keys θ apart on
// S³), slerp's angular speed is constant, the long way takes another path, nearly opposite
// keys give finite numbers, and Play advances t.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, set, settle, state } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const OPEN = 'lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.5';
const dot = (a, b) => a.reduce((s, x, i) => s + x * b[i], 0);

test('the naive lerp leaves the sphere: |lerp(0.5)| = cos(θ/2) < 1', async () => {
  const page = await browser.newPage(OPEN);
  await settle(page);
  const { interp } = await state(page);
  const theta = Math.acos(dot(interp.a, interp.b));
  assert.ok(interp.lerp_norm < 1, `${interp.lerp_norm}`);
  assert.ok(Math.abs(interp.lerp_norm - Math.cos(theta / 2)) < 1e-12, `${interp.lerp_norm} vs cos(θ/2) = ${Math.cos(theta / 2)}`);
  // The plot's samples say the same at t = 0.5, and slerp and nlerp stay on S³.
  const { plot } = interp;
  const mid = plot.t.indexOf(0.5);
  assert.ok(mid > 0);
  assert.equal(plot.lerp.norm[mid], interp.lerp_norm);
  for (const m of ['slerp', 'nlerp']) plot[m].norm.forEach((n) => assert.ok(Math.abs(n - 1) < 1e-12, `${m}: ${n}`));
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test("slerp's angular speed is constant (2θ per unit t); nlerp's and lerp's are not", async () => {
  const page = await browser.newPage(OPEN);
  const { interp } = await state(page);
  const theta = Math.acos(dot(interp.a, interp.b));
  const twoTheta = (2 * theta * 180) / Math.PI;
  for (const s of interp.plot.slerp.speed_deg) assert.ok(Math.abs(s - twoTheta) < 1e-4 * twoTheta, `slerp ${s} vs ${twoTheta}`);
  for (const m of ['nlerp', 'lerp']) {
    const v = interp.plot[m].speed_deg;
    assert.ok(Math.max(...v) - Math.min(...v) > 0.1 * twoTheta, `${m} varies: ${Math.min(...v)}..${Math.max(...v)}`);
  }
  await page.close();
});

test('way=long changes the path: the other end, −b', async () => {
  const page = await browser.newPage(OPEN);
  await set(page, `${OPEN.replace('t=0.5', 't=0.25')}`);
  const short = await state(page);
  await set(page, `${OPEN.replace('t=0.5', 't=0.25')}&way=long`);
  const long = await state(page);
  assert.equal(long.interp.way, 'long');
  const angle = (p, q) => (2 * Math.acos(Math.min(1, Math.abs(dot(p, q)))) * 180) / Math.PI;
  assert.ok(angle(short.q, long.q) > 10, `the camera at t = 0.25 differs by ${angle(short.q, long.q)}°`);
  // At t = 1 the long way ends at −b: the same orientation as b, the other point of S³.
  await set(page, `${OPEN.replace('t=0.5', 't=1')}&way=long`);
  const end = await state(page);
  end.interp.slerp.forEach((x, i) => assert.ok(Math.abs(x + end.interp.b[i]) < 1e-12, `slerp(1) = −b: ${end.interp.slerp}`));
  await page.close();
});

test('nearly opposite and nearly equal keys give finite numbers', async () => {
  const page = await browser.newPage(OPEN);
  for (const s of [
    'lesson=slerp&a=-0.6,0,0.8,0&b=0.6,0.000001,-0.8,0&t=0.5&interp=lerp',
    'lesson=slerp&a=-0.6,0,0.8,0&b=0.6,0.000001,-0.8,0&t=0.5&way=long',
    'lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.000001,0.8,0&t=0.5',
  ]) {
    await set(page, s);
    const st = await state(page);
    const numbers = [st.q, st.interp.slerp, st.interp.nlerp, st.interp.lerp, st.interp.lerp_norm, st.view, Object.values(st.interp.plot).map((c) => (Array.isArray(c) ? c : [c.norm, c.speed_deg]))].flat(4);
    numbers.forEach((x, i) => assert.ok(Number.isFinite(x), `${s}: number ${i} is ${x}`));
    assert.equal(await page.evaluate(() => window.hypercam.notice()), '');
  }
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('Play advances t', async () => {
  const page = await browser.newPage(OPEN.replace('t=0.5', 't=0'));
  await settle(page);
  const b = (await page.evaluate(() => window.hypercam.layout())).buttons['play-t'];
  assert.ok(b);
  await page.mouse.click(b.x + b.w / 2, b.y + b.h / 2);
  await page.waitForFunction(() => window.hypercam.state().interp.t > 0.1, null, { timeout: 10_000, polling: 100 });
  const b2 = (await page.evaluate(() => window.hypercam.layout())).buttons['play-t'];
  await page.mouse.click(b2.x + b2.w / 2, b2.y + b2.h / 2);
  await settle(page);
  const paused = (await state(page)).interp.t;
  await page.waitForTimeout(300);
  assert.equal((await state(page)).interp.t, paused, 'paused');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('after a drag the camera can become key a again', async () => {
  const page = await browser.newPage(OPEN);
  await settle(page);
  const { arcball } = await page.evaluate(() => window.hypercam.layout());
  const [cx, cy] = arcball.center;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 0.3 * arcball.radius, cy, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  const dragged = await state(page);
  assert.equal(dragged.interp, undefined, 'a drag makes the camera a free quaternion');
  const b = (await page.evaluate(() => window.hypercam.layout())).buttons['set-a'];
  assert.ok(b, 'the Set a button is offered');
  await page.mouse.click(b.x + b.w / 2, b.y + b.h / 2);
  await settle(page);
  const keyed = await state(page);
  assert.equal(keyed.interp.t, 0);
  // Exactly: the state string carries every digit (an angle through acos is not 0 for q·q = 1 - ε).
  assert.deepEqual(keyed.interp.a, dragged.q, 'a is the dragged camera');
  assert.deepEqual(keyed.q, dragged.q, 'and the camera did not move');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
