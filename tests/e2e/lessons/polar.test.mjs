// The polar lesson: at the pole a change of azimuth leaves the eye where it is and twists the
// view about the line of sight (the report's polar.twist_deg follows the azimuth, north +,
// south −: orientation(az, ±90°) = orientation(0, ±90°) Rz(±az), core/src/polar.rs); away
// from the pole it moves the eye. A real drag in the world view orbits, shift-drag pans the
// center, the wheel zooms.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, layout, settle, state } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const OPENING = 'lesson=polar&model=polar&polar=40,90,5';
const set = async (page, s) => {
  await page.evaluate((s) => window.hypercam.set(s), s);
  await settle(page);
  return state(page);
};
const dist = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));
const column = (m, j) => m.map((row) => row[j]);
const dot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
const cross = ([a, b, c], [x, y, z]) => [b * z - c * y, c * x - a * z, a * y - b * x];
/** The signed angle (degrees) from u to v about the unit axis n. */
const signedAngle = (u, v, n) => (Math.atan2(dot(cross(u, v), n), dot(u, v)) * 180) / Math.PI;
/** a − b on the circle, in (−180, 180]. */
const circleDiff = (a, b) => {
  const d = (((a - b) % 360) + 360) % 360;
  return d > 180 ? d - 360 : d;
};

test('the polar lesson opens from its URL without console errors, at the pole', async () => {
  const page = await browser.newPage(OPENING);
  await settle(page);
  const s = await state(page);
  assert.equal(s.lesson, 'polar');
  assert.equal(s.polar.elevation_deg, 90);
  assert.ok(Math.abs(s.polar.twist_deg - 40) < 1e-9, `twist ${s.polar.twist_deg}`);
  assert.equal(await page.evaluate(() => window.hypercam.notice()), '');
  const rows = await page.evaluate(() => window.hypercam.numbers());
  assert.ok(rows.some(([label, text]) => label === 'view twist' && text === '40°'), JSON.stringify(rows));
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('at the pole, changing azimuth twists the view (roll) but leaves the eye; away from it the eye moves', async () => {
  const page = await browser.newPage(OPENING);
  await settle(page);
  for (const [el, sign] of [[90, 1], [-90, -1]]) {
    const a = await set(page, `lesson=polar&model=polar&polar=40,${el},5`);
    const b = await set(page, `lesson=polar&model=polar&polar=100,${el},5`);
    assert.ok(dist(a.eye, b.eye) <= 1e-12, `el ${el}: the eye moved from ${a.eye} to ${b.eye}`);
    // The report's twist changes by the azimuth change, with the pole's sign.
    const twist = circleDiff(b.polar.twist_deg, a.polar.twist_deg);
    assert.ok(Math.abs(twist - sign * 60) < 1e-9, `el ${el}: twist changed by ${twist}°, expected ${sign * 60}°`);
    // And that is what the camera does: the line of sight (the back axis, column 2 of the
    // rotation) stays, the up vector (column 1) turns about it by the same angle.
    const [backA, backB] = [column(a.rotation, 2), column(b.rotation, 2)];
    assert.ok(dist(backA, backB) < 1e-12, `el ${el}: the line of sight turned`);
    const turned = signedAngle(column(a.rotation, 1), column(b.rotation, 1), backA);
    assert.ok(Math.abs(turned - sign * 60) < 1e-9, `el ${el}: up turned by ${turned}° about the line of sight`);
  }
  const a = await set(page, 'lesson=polar&model=polar&polar=40,20,5');
  const b = await set(page, 'lesson=polar&model=polar&polar=100,20,5');
  assert.ok(dist(a.eye, b.eye) > 1, `away from the pole the eye moved only ${dist(a.eye, b.eye)}`);
  assert.ok(Math.abs(b.polar.twist_deg) < 1e-9 && Math.abs(a.polar.twist_deg) < 1e-9, 'no twist away from the pole');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a real drag in the world view orbits (from the press point), shift-drag pans, the wheel zooms', async () => {
  const page = await browser.newPage('lesson=polar&model=polar&polar=40,20,5');
  await settle(page);
  const { world } = (await layout(page)).views;
  // Pointer positions are whole CSS px in Chromium's events.
  const [x0, y0] = [Math.round(world.x + 0.5 * world.w), Math.round(world.y + 0.4 * world.h)];
  const [x1, y1] = [Math.round(x0 + 0.25 * world.w), Math.round(y0 - world.h / 6)];
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  // The width is a full turn of azimuth, the height 180° of elevation (dragging up raises
  // the eye): about +90° and +30° here.
  await page.mouse.move(x1, y1, { steps: 8 });
  await settle(page);
  const dragged = await state(page);
  const [az, el] = [40 + (360 * (x1 - x0)) / world.w, 20 - (180 * (y1 - y0)) / world.h];
  assert.ok(Math.abs(dragged.polar.azimuth_deg - az) < 1e-9, `azimuth ${dragged.polar.azimuth_deg}, expected ${az}`);
  assert.ok(Math.abs(dragged.polar.elevation_deg - el) < 1e-9, `elevation ${dragged.polar.elevation_deg}, expected ${el}`);
  assert.ok(Math.abs(az - 130) < 1 && Math.abs(el - 50) < 1);
  assert.match(await page.evaluate(() => window.hypercam.canonical()), /polar=13\d(\.\d+)?,(4|5)\d(\.\d+)?,5/);
  // Past the pole the elevation stops at 90°.
  await page.mouse.move(x0, y0 - world.h, { steps: 6 });
  await settle(page);
  assert.equal((await state(page)).polar.elevation_deg, 90);
  // Back at the press point: exactly where it started.
  await page.mouse.move(x0, y0, { steps: 6 });
  await settle(page);
  await page.mouse.up();
  await settle(page);
  const back = await state(page);
  assert.ok(Math.abs(back.polar.azimuth_deg - 40) < 1e-9 && Math.abs(back.polar.elevation_deg - 20) < 1e-9, JSON.stringify(back.polar));

  // Shift-drag: the target moves, in the camera's image plane; the angles stay.
  await page.keyboard.down('Shift');
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x0 + 60, y0 - 30, { steps: 6 });
  await settle(page);
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await settle(page);
  const panned = await state(page);
  const moved = panned.target.map((v, i) => v - back.target[i]);
  assert.ok(Math.hypot(...moved) > 0.1, `the target moved only ${moved}`);
  assert.ok(Math.abs(dot(moved, column(back.rotation, 2))) < 1e-9, 'the pan is in the image plane');
  assert.ok(dot(moved, column(back.rotation, 0)) > 0 && dot(moved, column(back.rotation, 1)) > 0, 'it follows the pointer (right and up)');
  assert.ok(Math.abs(panned.polar.azimuth_deg - 40) < 1e-9, 'panning keeps the azimuth');

  // The wheel over the world view changes the radius multiplicatively: down moves away.
  await page.mouse.move(x0, y0);
  await page.mouse.wheel(0, 100);
  await settle(page);
  const out = await state(page);
  assert.ok(out.polar.radius > 5.5 && out.polar.radius < 7, `radius ${out.polar.radius} after wheel down`);
  assert.ok(Math.abs(out.distance - out.polar.radius) < 1e-12);
  await page.mouse.wheel(0, -100);
  await settle(page);
  const zoomedBack = await state(page);
  assert.ok(Math.abs(zoomedBack.polar.radius - 5) < 1e-9, `radius ${zoomedBack.polar.radius} after wheel back up`);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
