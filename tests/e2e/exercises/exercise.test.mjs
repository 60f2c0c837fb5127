// An exercise in the page (issue 21): its card asks the question and shows no answer before it
// is asked for (nor do the numbers, the mirror or state()); an answer typed in the card's
// fields and *Check*ed, or given to `hypercam.answer()`, is marked as `hypercam check` marks it
// (right, −q, and each mistake of the kind named, without the right answer until it may be
// shown); *Show the answer* shows it and `answers=hidden` has no such button; a bad answer is
// refused naming the field and loses nothing; the exercise module is fetched only with an
// exercise, once. The right answers and the mistakes' answers are computed here from first
// principles (the Hamilton product of the givens `hypercam inspect` reports), not read from the app.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { after, before, test } from 'node:test';
import { CLI, cliJson, cliPng, focusedPage, launch, qconj, qmul, set, settle } from '../support/helpers.mjs';

const PRODUCT = 'ex=product&seed=2';
const AXISANGLE = 'ex=axisangle&seed=2';

/** `hypercam check STATE ANSWER`'s verdict (exit 0 right, 1 wrong). */
function cliCheck(state, answer) {
  const run = spawnSync(CLI, ['check', state, answer], { encoding: 'utf8' });
  assert.ok(run.status === 0 || run.status === 1, `hypercam check ${state} ${answer}: ${run.stderr}`);
  return JSON.parse(run.stdout);
}

/**
 * The page's verdict is the CLI's: the same words, and the same error but in its last digits
 * (the wasm's acos is Rust's own, the CLI's the C library's: they may round apart by an ulp).
 */
function sameVerdict(page, cli) {
  assert.deepEqual({ ...page, error: 0 }, { ...cli, error: 0 }, 'the CLI\'s verdict');
  assert.ok(Math.abs(page.error - cli.error) <= 1e-9 * Math.max(1, cli.error), `error ${page.error} against the CLI's ${cli.error}`);
}

const qText = (q) => `q=${q.join(',')}`;
const text = (page, selector) => page.evaluate((s) => document.querySelector(s).textContent, selector);
const shown = (page, selector) => page.evaluate((s) => !document.querySelector(s).closest('[hidden]'), selector);
const labels = async (page) => (await page.evaluate(() => window.hypercam.numbers())).map(([l]) => l);
const moduleRequests = (page) => page.requests.filter((u) => /\/pkg\/hypercam_exercise(_bg\.wasm|\.js)$/.test(new URL(u).pathname));
/** Waits for the card to show the exercise of `state` (the module poses it after the frame). */
const cardOf = (page, question) => page.waitForFunction((q) => document.getElementById('exercise-question').textContent === q, question, { timeout: 60_000, polling: 50 });

let browser;
let page;
before(async () => {
  browser = await launch();
  page = await browser.newPage(PRODUCT);
  await cardOf(page, cliJson('inspect', PRODUCT).exercise.question);
  await settle(page);
});
after(async () => {
  await browser?.close();
});

test('the card asks the question, each field labelled, and no answer is shown anywhere before it is asked for', async () => {
  const { exercise } = cliJson('inspect', PRODUCT);
  assert.equal(await text(page, '#exercise-question'), exercise.question);
  assert.ok(await shown(page, '#exercise-check'));
  assert.ok(await shown(page, '#exercise-show'));
  assert.equal(await shown(page, '#exercise-answer'), false);
  const fields = await page.evaluate(() => [...document.querySelectorAll('#exercise-fields input')].map((i) => /** @type {HTMLInputElement} */ (i).labels[0].textContent));
  assert.deepEqual(fields, ['w', 'x', 'y', 'z']);
  // The numbers panel (and so the mirror) keeps the camera's numbers back.
  assert.deepEqual(await labels(page), ['exercise']);
  // The right answer's numbers, as the CLI prints them, are nowhere in the page's text, the
  // numbers or the report.
  const everywhere = await page.evaluate(() => document.body.innerText + JSON.stringify(window.hypercam.numbers()) + JSON.stringify(window.hypercam.state()));
  for (const v of exercise.answer.slice(2).split(',')) {
    if (!['0', '1', '-1', '0.5', '-0.5'].includes(v)) assert.ok(!everywhere.includes(v), `${v} of the answer is not shown`);
  }
  assert.equal(moduleRequests(page).length, 2, 'the exercise module: its glue and its wasm, once each');
  assert.deepEqual(page.consoleErrors, []);
});

test('answer(): right, −q (the sign matters in a product), and each mistake of the product named, as hypercam check marks them', async () => {
  const { givens, answer: right } = cliJson('inspect', PRODUCT).exercise;
  const q = qmul(givens.q1, givens.q2);
  const [w, x, y, z] = q;
  const cases = [
    [q.map((v) => -v), false, 'negated'],
    [qmul(givens.q2, givens.q1), false, 'product_order'],
    [qconj(q), false, 'conjugate'],
    [[x, y, z, w], false, 'scalar_last'],
  ];
  for (const [a, correct, diagnosis] of cases) {
    const answer = qText(a);
    const verdict = await page.evaluate((a) => window.hypercam.answer(a), answer);
    assert.equal(verdict.correct, correct, `${answer}: ${verdict.message}`);
    assert.equal(verdict.diagnosis, diagnosis, `${answer}: ${verdict.message}`);
    sameVerdict(verdict, cliCheck(PRODUCT, answer));
    // The card says it (its live region reads it out) but stops before the right answer that
    // a mistake's message names; the fields hold the answer given.
    const said = await text(page, '#exercise-verdict');
    assert.equal(said, verdict.message.split(' The right answer is ')[0]);
    assert.ok(!said.includes(right));
    const typed = await page.evaluate(() => [...document.querySelectorAll('#exercise-fields input')].map((i) => /** @type {HTMLInputElement} */ (i).value));
    assert.deepEqual(typed, answer.slice(2).split(','));
    assert.deepEqual(await labels(page), ['exercise'], 'still no numbers');
  }
  // The camera is the last answer: the views draw the student's answer.
  const camera = (await page.evaluate(() => window.hypercam.state())).q;
  const dot = camera.reduce((s, v, i) => s + v * [x, y, z, w][i], 0) / Math.hypot(x, y, z, w);
  assert.ok(Math.abs(Math.abs(dot) - 1) < 1e-9, `the camera turned to the answer: ${camera}`);
});

test('a right answer shows the answer, and the numbers come back', async () => {
  const { answer } = cliJson('inspect', PRODUCT).exercise;
  const verdict = await page.evaluate((a) => window.hypercam.answer(a), answer);
  assert.equal(verdict.correct, true);
  assert.equal(await text(page, '#exercise-verdict'), verdict.message);
  assert.equal(await text(page, '#exercise-answer'), `The answer: ${answer}`);
  assert.ok(await shown(page, '#exercise-answer'));
  await settle(page);
  assert.ok((await labels(page)).includes('q [w x y z]'), 'the camera\'s numbers are back');
});

test('typing in the card: a bad number is refused naming it and the exercise is kept; then −q, right as well', async () => {
  const { exercise } = cliJson('inspect', AXISANGLE);
  await set(page, AXISANGLE);
  await cardOf(page, exercise.question);
  assert.deepEqual(await labels(page), ['exercise'], 'another exercise: its answer is kept back again');
  const minus = exercise.answer.slice(2).split(',').map((v) => String(-Number(v)));
  for (const [i, v] of ['x', ...minus.slice(1)].entries()) await page.fill(`#exercise-field-${i + 1}`, v);
  await page.click('#exercise-check');
  await page.waitForFunction(() => document.getElementById('exercise-verdict').textContent !== '');
  assert.match(await text(page, '#exercise-verdict'), /^Not marked: q: 'x' is not a finite number/);
  assert.equal(await page.evaluate(() => window.hypercam.canonical()), AXISANGLE, 'the exercise is kept');
  // Enter in a field checks as well; the app's keys (Shift + an arrow turns the camera) stay out
  // of the card's fields.
  await page.fill('#exercise-field-1', minus[0]);
  const before = await page.evaluate(() => window.hypercam.state().q);
  await page.press('#exercise-field-1', 'Shift+ArrowLeft');
  await settle(page);
  assert.deepEqual(await page.evaluate(() => window.hypercam.state().q), before, 'a key typed in the card turns nothing');
  await page.press('#exercise-field-1', 'Enter');
  const cli = cliCheck(AXISANGLE, `q=${minus.join(',')}`);
  assert.equal(cli.diagnosis, 'negated');
  assert.equal(cli.correct, true);
  await page.waitForFunction((m) => document.getElementById('exercise-verdict').textContent === m, cli.message);
  assert.equal(await text(page, '#exercise-answer'), `The answer: ${exercise.answer}`);
  assert.deepEqual(page.consoleErrors, []);
});

test('hints one at a time; Show the answer shows it; answers=hidden has no such button; a bad answer() names the field', async () => {
  await set(page, '');
  await set(page, PRODUCT);
  const { hints, question } = cliJson('inspect', PRODUCT).exercise;
  await cardOf(page, question);
  assert.ok(hints.length >= 2, 'the product has hints');
  for (let i = 1; i <= hints.length; i++) {
    await page.click('#exercise-hint');
    const shownHints = await page.evaluate(() => [...document.querySelectorAll('#exercise-hints li')].map((li) => li.textContent));
    assert.deepEqual(shownHints, hints.slice(0, i), `hint ${i}`);
  }
  assert.equal(await shown(page, '#exercise-hint'), false, 'no more hints: the button goes');
  await page.click('#exercise-show');
  assert.equal(await text(page, '#exercise-answer'), `The answer: ${cliJson('inspect', PRODUCT).exercise.answer}`);
  await settle(page);
  assert.ok((await labels(page)).includes('q [w x y z]'), 'the numbers are back');

  const hidden = `${PRODUCT}&answers=hidden`;
  await set(page, hidden);
  await page.waitForFunction(() => document.getElementById('exercise-show').hidden);
  assert.equal(await shown(page, '#exercise-answer'), false);

  const error = await page.evaluate(() => window.hypercam.answer('q=1,0,0').then(() => 'resolved', (e) => e.message));
  assert.match(error, /^answer\(\): q: /);
  assert.equal(await page.evaluate(() => window.hypercam.canonical()), hidden, 'nothing changed');
  await set(page, '');
  await page.waitForFunction(() => document.getElementById('exercise').hidden, null, { timeout: 10_000 });
  const none = await page.evaluate(() => window.hypercam.answer('q=1,0,0,0').then(() => 'resolved', (e) => e.message));
  assert.match(none, /ex: the state has no exercise/);
  assert.deepEqual(page.consoleErrors, []);
});

test('a picture of an exercise has its card below the views, as hypercam render draws it, in a panel=none embed too; one that cannot be posed is refused by name', async () => {
  const state = 'ex=axisangle&seed=5&panel=none';
  await set(page, state);
  await cardOf(page, cliJson('inspect', state).exercise.question);
  const { bytes, canonical } = await page.evaluate(async () => ({ bytes: Array.from(await window.hypercam.png({ width: 800, height: 450 })), canonical: window.hypercam.canonical() }));
  assert.match(canonical, /ex=axisangle/);
  assert.ok(cliPng(canonical, ['--size', '800x450']).equals(Buffer.from(bytes)), `byte-identical to hypercam render '${canonical}' --size 800x450`);
  await set(page, 'ex=ndc&ex_near=5&ex_far=2');
  const refused = await page.evaluate(() => window.hypercam.png({ width: 320, height: 180 }).then(() => 'drawn', (e) => e.message));
  assert.match(refused, /^png\(\): .*ex_far/);
  assert.deepEqual(page.consoleErrors, []);
});

test('Ctrl+P prints a handout whose picture asks the exercise (its card, as hypercam render draws it) and whose numbers keep the answer back', async () => {
  const state = 'ex=slerp&seed=2';
  const printing = await focusedPage(browser, state);
  await cardOf(printing, cliJson('inspect', state).exercise.question);
  await printing.evaluate(() => {
    window['printed'] = 0;
    window.print = () => window['printed']++;
    // The handout's picture is a blob: URL, which the page's CSP lets no fetch() read: keep the blobs.
    const make = URL.createObjectURL;
    window['blobs'] = [];
    URL.createObjectURL = (blob) => {
      window['blobs'].push(blob);
      return make.call(URL, blob);
    };
  });
  // The views have the focus (focusedPage), so Ctrl+P is the app's: it fills the handout first.
  await printing.keyboard.press('Control+p');
  await printing.waitForFunction(() => window['printed'] > 0, null, { timeout: 30_000 });
  const { bytes, canonical, numbers } = await printing.evaluate(async () => {
    const png = new Uint8Array(await window['blobs'].at(-1).arrayBuffer());
    return { bytes: Array.from(png), canonical: document.getElementById('handout-state').textContent, numbers: document.getElementById('handout-numbers').textContent };
  });
  assert.ok(cliPng(canonical, ['--size', '1920x1080']).equals(Buffer.from(bytes)), `the handout's picture is hypercam render '${canonical}' --size 1920x1080`);
  const { exercise } = cliJson('inspect', state);
  for (const n of exercise.answer.split('=')[1].split(',')) assert.ok(!numbers.includes(n), `the handout's numbers hold the answer's ${n}`);
  assert.deepEqual(printing.consoleErrors, []);
  await printing.close();
});

test('a first view without an exercise fetches no exercise module', async () => {
  const plain = await browser.newPage('');
  await settle(plain);
  assert.deepEqual(moduleRequests(plain), []);
  assert.ok(await plain.evaluate(() => document.getElementById('exercise').hidden));
  await plain.close();
});

test('reach without a drag: the card\'s turn buttons turn the camera onto the target, and Check marks it right', async () => {
  const state = 'ex=reach&seed=3';
  const { exercise } = cliJson('inspect', state);
  await set(page, state);
  await cardOf(page, exercise.question);
  // The target is a turn about the camera's up axis, then about its right axis (q = Ry(a) Rx(b)),
  // each a whole number of 15° steps: read them back from q (w = cos a/2 cos b/2, x = cos a/2
  // sin b/2, y = sin a/2 cos b/2).
  const [w, x, y] = exercise.givens.q;
  const steps = (rad) => Math.round((rad * 180) / Math.PI / 15);
  const yaw = steps(2 * Math.atan2(y, w));
  const pitch = steps(2 * Math.atan2(x, w));
  assert.ok(yaw !== 0 || pitch !== 0, 'the target is not the start');
  const { views } = await page.evaluate(() => window.hypercam.layout());
  assert.ok(views.target && views.camera, 'the target\'s picture is a view');
  assert.ok(Math.abs(views.target.y - views.camera.y) < 1 && views.target.x > views.camera.x, 'beside the camera\'s');
  for (let i = 0; i < Math.abs(yaw); i++) await page.click(yaw > 0 ? '#exercise-turn-left' : '#exercise-turn-right');
  for (let i = 0; i < Math.abs(pitch); i++) await page.click(pitch > 0 ? '#exercise-turn-up' : '#exercise-turn-down');
  await settle(page);
  await page.click('#exercise-check');
  await page.waitForFunction(() => document.getElementById('exercise-verdict').className === 'right', null, { timeout: 10_000 });
  assert.match(await text(page, '#exercise-verdict'), /^Right/);
  const turns = await page.evaluate(() => [...document.querySelectorAll('.exercise-turns button')].map((b) => b.getAttribute('aria-label')));
  assert.equal(turns.length, 6);
  assert.ok(turns.every((t) => /^Turn the camera .+ by 15°$/.test(t)), 'each turn button says what it does');
  assert.deepEqual(page.consoleErrors, []);
});
