// The conventions view in the page (issue 22): in every lesson, closed until opened (a click on
// its header writes `conv=all`); `conv=NAME` makes the numbers speak that system, as `hypercam
// inspect` computes it; scipy's own `as_quat()` pasted into the view's field turns the camera
// to scipy's rotation (scipy runs here, as the oracles do: .ci/run installs it); "Which
// convention is this?" names scipy for scipy's pair; the link to the conventions' statement
// is on the page's origin.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { after, before, test } from 'node:test';
import { cliJson, launch, layout, lessonRegistry, rotationAngleDeg, set, settle, state } from '../support/helpers.mjs';

const PYTHON = process.env.PYTHON || 'python3';

/** Runs `code` in Python with scipy; its stdout. */
function python(code) {
  const run = spawnSync(PYTHON, ['-c', code], { encoding: 'utf8' });
  assert.equal(run.error, undefined, `${PYTHON} could not be run: ${run.error}`);
  assert.ok(!/No module named/.test(run.stderr), `this test needs scipy: ${PYTHON} -m pip install -r tests/oracles/requirements.txt\n${run.stderr}`);
  assert.equal(run.status, 0, run.stderr);
  return run.stdout.trim();
}

let browser;
let page;
before(async () => {
  browser = await launch();
  page = await browser.newPage('');
  await settle(page);
});
after(async () => {
  await browser?.close();
});

const numbers = async () => Object.fromEntries(await page.evaluate(() => window.hypercam.numbers()));
/** The numbers in a row's text. @param {string} text */
const values = (text) => (text.match(/[−-]?\d+(\.\d+)?/g) || []).map((v) => Number(v.replace('−', '-')));

/**
 * The rectangle of the panel's `name` (layout().buttons), scrolled into the 720 px page by the
 * mouse wheel over the panel, as a user would.
 */
async function inView(name) {
  for (let i = 0; i < 40; i++) {
    const r = (await layout(page)).buttons[name];
    assert.ok(r, `the panel shows ${name}`);
    if (r.y >= 40 && r.y + r.h <= 680) return r;
    await page.mouse.move(150, 360);
    await page.mouse.wheel(0, Math.max(-400, Math.min(400, r.y - 300)));
    await settle(page);
  }
  assert.fail(`${name} never came into view`);
}

/** Clicks the middle of `r`. */
async function click(r) {
  await page.mouse.click(r.x + r.w / 2, r.y + r.h / 2);
  await settle(page);
}

test('the conventions view is in every lesson, closed until its header is clicked, which writes conv=all', async () => {
  for (const lesson of lessonRegistry()) {
    await set(page, lesson.state);
    await settle(page);
    const l = await layout(page);
    assert.ok(l.buttons.conventions, `${lesson.name}: the view's header`);
    assert.equal(l.buttons['which-quat'], undefined, `${lesson.name}: closed, nothing of it laid out`);
  }
  await set(page, 'q=0.9,0.1,0.3,-0.2');
  await settle(page);
  await click(await inView('conventions'));
  const s = await state(page);
  assert.equal(s.presentation.conv, 'all');
  assert.match(s.state, /&conv=all$/);
  assert.ok((await layout(page)).buttons['which-quat'], 'open: "Which convention is this?"');
  assert.deepEqual(page.consoleErrors, []);
});

const moduleRequests = () => page.requests.filter((u) => /\/pkg\/hypercam_conventions(_bg\.wasm|\.js)$/.test(new URL(u).pathname));

test('the first view fetches none of the conventions module; the view\'s code fetches it once, and it is the CLI\'s', async () => {
  assert.deepEqual(moduleRequests(), [], 'not with the first view, nor with the view open on all');
  const text = 'q=0.9,0.1,0.3,-0.2&target=1,2,3&conv=opencv';
  await set(page, text);
  await settle(page);
  await page.waitForFunction(() => window.hypercam.layout().buttons['conv-copy'], null, { timeout: 60_000, polling: 100 });
  await settle(page);
  assert.deepEqual(moduleRequests().map((u) => new URL(u).pathname).sort(), ['/pkg/hypercam_conventions.js', '/pkg/hypercam_conventions_bg.wasm'], 'its glue and its wasm, once each');
  // The code shown is the CLI's (the same function, in the module).
  assert.equal((await layout(page)).said['conv-snippet'], cliJson('inspect', text).convention.snippet);
  await set(page, 'conv=scipy');
  await settle(page);
  assert.equal(moduleRequests().length, 2, 'not fetched again');
});

test('conv=opencv makes the numbers speak OpenCV, as hypercam inspect computes it', async () => {
  const text = 'q=0.9,0.1,0.3,-0.2&target=1,2,3&conv=opencv';
  await set(page, text);
  await settle(page);
  const want = cliJson('inspect', text).convention;
  assert.equal(want.name, 'opencv');
  const s = await state(page);
  assert.deepEqual(s.convention.quat, want.quat, 'the page\'s report is the CLI\'s');
  assert.deepEqual(s.convention.matrix, want.matrix);
  const n = await numbers();
  const close = (got, wanted, what) => wanted.forEach((v, i) => assert.ok(Math.abs(got[i] - v) <= 5e-5, `${what}[${i}]: ${got[i]} vs ${v}`));
  close(values(n['opencv\nq [w x y z]']), want.quat, 'q');
  close(values(n['opencv\nworld to camera']), want.matrix.flat(), 'R');
  close(values(n['opencv\nt']), want.translation, 't');
  // The lecture's rows stay, and the state string is still the lecture's.
  close(values(n['q [w x y z]']), s.q, 'the lecture\'s q');
  assert.ok(s.state.startsWith('q=0.9'), s.state);
});

test('scipy\'s as_quat() pasted into the view turns the camera to scipy\'s rotation', async () => {
  await set(page, 'conv=scipy');
  await settle(page);
  const printed = python("from scipy.spatial.transform import Rotation as R; print(R.from_euler('xyz', [10, 20, 30], degrees=True).as_quat())");
  const matrix = JSON.parse(python("import json; from scipy.spatial.transform import Rotation as R; print(json.dumps(R.from_euler('xyz', [10, 20, 30], degrees=True).as_matrix().tolist()))"));
  await click(await inView('conv-quat'));
  await page.keyboard.type(printed);
  await page.keyboard.press('Enter');
  await settle(page);
  const s = await state(page);
  const [x, y, z, w] = values(printed);
  const length = Math.hypot(x, y, z, w);
  // The same orientation, w first (scipy prints 8 decimals: the state holds them normalized).
  [w, x, y, z].forEach((v, i) => assert.ok(Math.abs(s.q[i] - v / length) < 1e-12, `q ${s.q} for scipy's ${printed}`));
  assert.ok(rotationAngleDeg(s.q, [w, x, y, z].map((v) => v / length)) < 1e-4);
  s.rotation.flat().forEach((v, i) => assert.ok(Math.abs(v - matrix.flat()[i]) < 1e-7, `R[${i}]: ${v} vs scipy's ${matrix.flat()[i]}`));
  assert.ok(s.state.startsWith('q='), `q= is the lecture's, w first: ${s.state}`);
  // A paste of three numbers says so, and the camera stays.
  await click(await inView('conv-quat'));
  await page.keyboard.press('Control+A');
  await page.keyboard.type('1 2 3');
  await page.keyboard.press('Enter');
  await settle(page);
  assert.deepEqual((await state(page)).q, s.q);
  assert.equal((await layout(page)).said['conv-error'], 'q: 4 numbers wanted, 3 found');
  assert.deepEqual(page.consoleErrors, []);
});

test('"Which convention is this?" names scipy for the quaternion and matrix scipy printed', async () => {
  await set(page, 'conv=all');
  await settle(page);
  const q = python("from scipy.spatial.transform import Rotation as R; print(R.from_euler('xyz', [10, 20, 30], degrees=True).as_quat())");
  const m = python("from scipy.spatial.transform import Rotation as R; print(R.from_euler('xyz', [10, 20, 30], degrees=True).as_matrix())");
  await click(await inView('which-quat'));
  await page.keyboard.type(q);
  await click(await inView('which-beside'));
  await page.keyboard.type(m);
  await click(await inView('which-check'));
  const want = cliJson('conventions', '--which', q, m);
  assert.ok(want.agree.includes('scipy') && !want.agree.includes('transforms3d'), JSON.stringify(want));
  // What the canvas draws, as the panel said it (layout().said).
  const said = (await layout(page)).said['which-answer'];
  assert.ok(said, 'the view answered');
  assert.ok(said.startsWith(`They agree in: ${want.agree.join(', ')}.`), said);
  assert.match(said, /x, y, z, w: the scalar last/);
  // And read out by the screen-reader mirror.
  await page.waitForFunction((s) => document.getElementById('sr-said').textContent === s, said, { timeout: 5000 });
  assert.deepEqual(page.consoleErrors, []);
});

test('the view links to the conventions\' statement on the page\'s own origin', async () => {
  const res = await page.evaluate(async () => {
    const r = await fetch('conventions.html');
    return { ok: r.ok, text: await r.text() };
  });
  assert.ok(res.ok, 'dist/conventions.html is served');
  assert.match(res.text, /<td><code>scipy<\/code><\/td>/, 'the table of systems');
  assert.match(res.text, /camera looks down its local -Z/, 'the lecture\'s own');
  assert.doesNotMatch(res.text, /https?:\/\/(?!localhost)/, 'nothing from elsewhere');
});
