// Every lesson of the core's registry (`hypercam lessons`) opens from its URL in the browser
// without console errors, and the page reports the same numbers as `hypercam inspect` of that
// state: a new lesson is tested here without touching this file.
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { ROOT, cliJson, launch, lessonRegistry, settle } from '../support/helpers.mjs';

const lessons = lessonRegistry();

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

test('the registry lists each lesson once, with its folder in the core and its panel in the app', () => {
  const names = lessons.map((l) => l.name);
  assert.ok(names.length > 0);
  assert.deepEqual([...new Set(names)], names, 'each name once');
  const missing = names.filter((name) => !existsSync(join(ROOT, 'core', 'src', 'lessons', name, 'mod.rs')) || !existsSync(join(ROOT, 'web', 'src', 'lessons', `${name}.rs`)));
  assert.deepEqual(missing, [], 'core/src/lessons/NAME/ and web/src/lessons/NAME.rs');
});

test('every lesson of the registry has its own browser test beside this file', () => {
  const missing = lessons.map((l) => l.name).filter((name) => !existsSync(new URL(`./${name}.test.mjs`, import.meta.url)));
  assert.deepEqual(missing, [], 'tests/e2e/lessons/NAME.test.mjs');
});

for (const lesson of lessons) {
  test(`lesson ${lesson.name} opens from its URL with the numbers of hypercam inspect`, async () => {
    const page = await browser.newPage(lesson.state);
    await settle(page);
    const state = await page.evaluate(() => window.hypercam.state());
    assert.equal(state.lesson, lesson.name);
    assert.equal(await page.evaluate(() => window.hypercam.notice()), '');
    assert.deepEqual(page.consoleErrors, []);
    const expected = cliJson('inspect', lesson.state);
    // wasm's and the native libm's sin and cos may differ in the last bit.
    state.q.forEach((x, i) => assert.ok(Math.abs(x - expected.q[i]) < 1e-12, `q[${i}]: ${x} vs ${expected.q[i]}`));
    assert.equal(state.euler.gimbal_lock, expected.euler.gimbal_lock);
    assert.equal(state.euler.dof, expected.euler.dof);
    await page.close();
  });
}

test('at the Euler lesson\'s opening state the angles have 2 degrees of freedom', async () => {
  const euler = lessons.find((l) => l.name === 'euler');
  const page = await browser.newPage(euler.state);
  await settle(page);
  const state = await page.evaluate(() => window.hypercam.state());
  assert.equal(state.euler.gimbal_lock, true);
  assert.equal(state.euler.dof, 2);
  await page.close();
});

test('a URL that names only the lesson offers its opening state: Start the lesson', async () => {
  const euler = lessons.find((l) => l.name === 'euler');
  const page = await browser.newPage('lesson=euler');
  await settle(page);
  const before = await page.evaluate(() => window.hypercam.state());
  assert.equal(before.state, 'lesson=euler');
  assert.equal(before.euler.dof, 3, 'the default camera is not at lock');
  const b = (await page.evaluate(() => window.hypercam.layout())).buttons['lesson-start'];
  assert.ok(b, 'the lesson panel has the button');
  await page.mouse.click(b.x + b.w / 2, b.y + b.h / 2);
  await settle(page);
  const after = await page.evaluate(() => window.hypercam.state());
  const expected = cliJson('inspect', euler.state);
  assert.equal(after.state, expected.state);
  assert.equal(after.euler.dof, 2);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
