// The example deck (dist/deck/, reveal.js with hypercam-reveal.js) on one site embedding the
// app from another, as in a lecture: the deck on http://localhost:P1, the app on
// http://127.0.0.1:P2 (a cross-site iframe in its own process). The deck's keys work on
// load, after a drag and with the app arriving late; fragments drive the app; a drag
// released outside the iframe ends; Esc and Tab leave the app; the messages are answered; an
// exercise set in a slide posts each answer's verdict to the deck.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { cliJson, launchTwoSites, lessonRegistry, qmul, settle } from '../support/helpers.mjs';

const LESSONS = lessonRegistry();
const slideOf = (name) => 1 + LESSONS.findIndex((l) => l.name === name); // slide 0 is the title
const keyState = (name, key) => LESSONS.find((l) => l.name === name).key_states.find((k) => k.name === key).state;

/** Opens the deck with the app from the other site; waits for reveal. */
async function openDeck(b, query = '', hash = '') {
  const page = await b.newPage(`/deck/?app={app}${query}${hash}`);
  await page.waitForFunction(() => window.Reveal && Reveal.isReady());
  // Every message the deck's window gets from the apps, as parsed JSON.
  await page.evaluate(() => {
    window.received = [];
    window.addEventListener('message', (e) => {
      try {
        const msg = JSON.parse(e.data);
        if (msg.namespace === 'hypercam') window.received.push(msg);
      } catch {
        // not JSON: not ours
      }
    });
  });
  return page;
}

/**
 * The app's frame of a lesson's slide, once its app has drawn its first frame (or, with
 * `{ drawn: false }`, once eframe has started in it: an iframe out of view draws no frame,
 * Chromium runs no animation frames in a cross-site iframe that is not shown).
 */
async function appFrame(page, b, lesson, { drawn = true, timeout = 60_000 } = {}) {
  const t0 = Date.now();
  let frame;
  while (!(frame = page.frames().find((f) => f.url().startsWith(b.appOrigin) && f.url().includes(`lesson=${lesson}`)))) {
    if (Date.now() - t0 > timeout) throw new Error(`no iframe of the ${lesson} lesson was loaded`);
    await new Promise((r) => setTimeout(r, 50));
  }
  if (drawn) {
    await frame.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout, polling: 50 });
    await frame.evaluate(() => window.hypercam.ready); // the page has seen that first frame too
  }
  // eframe's start: its text input (which it focuses at once, unguarded) is in the page.
  else await frame.waitForFunction(() => !!document.querySelector('#hypercam-canvas + input'), null, { timeout, polling: 50 });
  return frame;
}

const indices = (page) => page.evaluate(() => {
  const { h, f } = Reveal.getIndices();
  return { h, f: f === undefined ? -1 : f };
});
const topFocus = (page) => page.evaluate(() => document.activeElement.tagName);
const frameFocus = (frame) => frame.evaluate(() => ({ focused: document.hasFocus(), active: document.activeElement.tagName }));
const q = (frame) => frame.evaluate(() => window.hypercam.state().q);

/**
 * A point of the app's page (its CSS px, e.g. from layout()) in the deck's page coordinates:
 * reveal scales the slide, and with it the iframe, by a CSS transform.
 */
async function toDeck(page, [x, y]) {
  return page.evaluate(([x, y]) => {
    const iframe = document.querySelector('section.present iframe');
    const r = iframe.getBoundingClientRect();
    const scale = r.width / iframe.offsetWidth;
    return [r.left + (iframe.clientLeft + x) * scale, r.top + (iframe.clientTop + y) * scale];
  }, [x, y]);
}

/**
 * Moves the pointer to `[x, y]` of the deck's page once the app's frame hears the pointer
 * there. After reveal.js animates a slide back into place (the overview), Chromium routes input
 * to a cross-site iframe by its compositor's hit test, which learns the iframe's new place a
 * moment after the layout has it: a click before that goes to the deck's page (to the iframe
 * element, which then has the deck's focus while the app has none), and a Tab then leaves the
 * iframe at once. So: moves (a pixel to and fro, no button) until the app's page sees one.
 */
async function pointAtApp(page, frame, [x, y]) {
  await frame.evaluate(() => {
    window['__heard'] = 0;
    window.addEventListener('pointermove', () => { window['__heard']++; }, true);
  });
  for (let i = 0; !(await frame.evaluate(() => window['__heard'] > 0)); i++) {
    if (i === 500) throw new Error(`the app's frame heard none of 500 pointer moves at ${x}, ${y}`);
    await page.mouse.move(x + ((i + 1) % 2), y);
  }
  await page.mouse.move(x, y);
}

/** The centre of the app's world view, in the deck's page coordinates. */
async function worldCentre(page, frame) {
  const v = (await frame.evaluate(() => window.hypercam.layout())).views.world;
  return toDeck(page, [v.x + v.w / 2, v.y + v.h / 2]);
}

/** Posts a message to the present slide's iframe, from the deck's page. */
const postToApp = (page, data) => page.evaluate((data) => {
  document.querySelector('section.present iframe').contentWindow.postMessage(data, '*');
}, data);

/**
 * Waits for a message from an app, received after the first `from`, for which `pred(message,
 * arg)` holds. The predicate runs here, in the test (the deck's policy allows no eval), on the
 * messages read from the page every 50 ms.
 */
async function waitMessage(page, from, pred, arg = null, timeout = 15_000) {
  const t0 = Date.now();
  for (;;) {
    const received = await page.evaluate((from) => window.received.slice(from), from);
    const match = received.find((m) => pred(m, arg));
    if (match) return match;
    if (Date.now() - t0 > timeout) throw new Error(`no message for ${pred} in ${timeout} ms (got ${JSON.stringify(received).slice(0, 300)})`);
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
}
/**
 * On the title slide with the first lesson's app preloaded (`frame`): the deck keeps the
 * keyboard, ArrowRight goes to the lesson's slide, where the app, shown now, draws and still
 * leaves the keys to the deck (the next ArrowRight shows the first fragment). Closes the page.
 */
async function arrowsStayWithTheDeck(page, frame) {
  assert.equal(await topFocus(page), 'BODY');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => Reveal.getIndices().h === 1);
  await frame.waitForFunction(() => window.hypercam.frames() > 2);
  assert.equal(await topFocus(page), 'BODY');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => Reveal.getIndices().f === 0);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
}

const receivedCount = (page) => page.evaluate(() => window.received.length);

describe('the example deck, embedding the app from another site', () => {
  let b;
  before(async () => {
    b = await launchTwoSites();
  });
  after(async () => {
    await b?.close();
  });

  test('a title slide, then one slide per lesson: its title, sentence, opening state and key states as fragments', async () => {
    const page = await openDeck(b);
    const slides = await page.evaluate(() => [...document.querySelectorAll('.reveal .slides > section')].map((s) => ({
      lesson: s.dataset.lesson,
      title: (s.querySelector('h1, h2') || {}).textContent,
      sentence: (s.querySelector('.sentence') || {}).textContent,
      iframe: s.querySelector('iframe') && (s.querySelector('iframe').getAttribute('data-src') || s.querySelector('iframe').src),
      fragments: [...s.querySelectorAll('.fragment[data-hypercam-state]')].map((f) => [f.dataset.hypercamKey, f.dataset.hypercamState]),
    })));
    assert.equal(slides.length, 1 + LESSONS.length + 1, 'a title, the lessons, an exercise');
    const exercise = slides[slides.length - 1];
    assert.equal(exercise.title, 'Exercise');
    assert.equal(exercise.iframe, `${b.appOrigin}/index.html#ex=quat&seed=3&panel=none`);
    assert.deepEqual(exercise.fragments, [[undefined, 'ex=product&seed=2&panel=none']]);
    assert.equal(slides[0].iframe, null, 'the title slide has no app');
    LESSONS.forEach((l, i) => {
      const s = slides[i + 1];
      assert.equal(s.lesson, l.name);
      assert.equal(s.title, l.title);
      assert.equal(s.sentence, l.summary + '.');
      assert.equal(s.iframe, `${b.appOrigin}/index.html#${l.state}&panel=none`, `${l.name}: the iframe opens the lesson's state, app from ?app=`);
      assert.deepEqual(s.fragments, l.key_states.slice(1).map((k) => [k.name, `${k.state}&panel=none`]), `${l.name}: the fragments are the key states`);
    });
    // reveal.js is served with the deck: no CDN, no request outside the two sites.
    for (const url of page.requests) {
      assert.ok(url.startsWith(b.deckOrigin + '/') || url.startsWith(b.appOrigin + '/') || url.startsWith('data:'), `request elsewhere: ${url}`);
    }
    assert.ok(page.requests.some((u) => u === `${b.deckOrigin}/deck/reveal/reveal.js`));
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('on a slide, L shares the app\'s own link; while it is open the deck\'s keys stay in it, Esc closes it', async () => {
    const page = await openDeck(b, '', `#/${slideOf('euler')}`);
    const frame = await appFrame(page, b, 'euler');
    const [x, y] = await worldCentre(page, frame);
    await page.mouse.click(x, y - 60); // the focus, no turn
    await page.keyboard.press('l');
    await frame.waitForFunction(() => !document.getElementById('share').hidden);
    const link = await frame.evaluate(() => /** @type {HTMLInputElement} */ (document.getElementById('share-link')).value);
    // In the slide's small frame the code comes first: all of it is in view, beside the link.
    const qr = await frame.evaluate(() => {
      const r = document.getElementById('share-qr').getBoundingClientRect();
      return { r: [r.left, r.top, r.right, r.bottom], w: innerWidth, h: innerHeight };
    });
    assert.ok(qr.r[0] >= 0 && qr.r[1] >= 0 && qr.r[2] <= qr.w && qr.r[3] <= qr.h, `the code is in the frame: ${JSON.stringify(qr)}`);
    // The deck's URL never changes: the link is the app's own, with the slide's state and its panel back.
    const canonical = await frame.evaluate(() => window.hypercam.canonical());
    assert.equal(link, `${b.appOrigin}/index.html#${encodeURI(canonical.replace(/&?panel=none/, ''))}`);
    const at = await indices(page);
    // (Not Space: on the focused Close button it is a click, as on any button.)
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('PageDown');
    await new Promise((r) => setTimeout(r, 300));
    assert.equal(await frame.evaluate(() => document.getElementById('share').hidden), false, 'still open');
    assert.deepEqual(await indices(page), at, 'the overlay has the keyboard: the deck did not move');
    await page.keyboard.press('Escape');
    await frame.waitForFunction(() => document.getElementById('share').hidden);
    assert.equal(await page.evaluate(() => Reveal.isOverview()), false, 'Esc closed the overlay, not opened the overview');
    assert.deepEqual(await indices(page), at);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('no focus taken on load: ArrowRight on the title slide advances, and again once the app has started', async () => {
    const page = await openDeck(b);
    assert.equal(await topFocus(page), 'BODY');
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => Reveal.getIndices().h === 1);
    const frame = await appFrame(page, b, 'matrices');
    await frame.waitForFunction(() => window.hypercam.frames() > 2);
    assert.equal(await topFocus(page), 'BODY', 'the app did not take the focus');
    assert.equal((await frameFocus(frame)).focused, false);
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => Reveal.getIndices().f === 0);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('with preloaded iframes, ArrowRight on the title slide advances after the next slide\'s app started', async () => {
    const page = await openDeck(b, '&preloadIframes=true');
    const frame = await appFrame(page, b, 'matrices', { drawn: false }); // loaded while the title is shown
    assert.deepEqual(await indices(page), { h: 0, f: -1 });
    await arrowsStayWithTheDeck(page, frame);
  });

  test('after a drag in the app, ArrowRight, PageDown and Space advance the deck; Shift+ArrowRight stays in the app', async () => {
    const page = await openDeck(b, '', `#/${slideOf('matrices')}`);
    const frame = await appFrame(page, b, 'matrices');
    const [x, y] = await worldCentre(page, frame);
    const q0 = await q(frame);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 40, y + 10, { steps: 5 });
    await page.mouse.up();
    await frame.waitForFunction((q0) => JSON.stringify(window.hypercam.state().q) !== JSON.stringify(q0), q0);
    assert.equal((await frameFocus(frame)).active, 'CANVAS', 'the press gave the app the focus');

    const from = await receivedCount(page);
    const dragged = await q(frame);
    await page.keyboard.press('Shift+ArrowRight'); // the app's: a turn of the camera
    await frame.waitForFunction((q1) => JSON.stringify(window.hypercam.state().q) !== JSON.stringify(q1), dragged);
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => Reveal.getIndices().f === 0);
    assert.deepEqual(await indices(page), { h: slideOf('matrices'), f: 0 }, 'Shift+ArrowRight did not move the deck');
    await page.keyboard.press('PageDown');
    await page.waitForFunction(() => Reveal.getIndices().f === 1);
    await page.keyboard.press('Space');
    await page.waitForFunction((h) => Reveal.getIndices().h === h, slideOf('matrices') + 1);
    // Each forwarded key is also posted for other deck tools (after reveal's call); the app's own key is not.
    await page.waitForFunction((from) => window.received.slice(from).filter((m) => m.eventName === 'key').length >= 3, from);
    const keys = await page.evaluate((from) => window.received.slice(from).filter((m) => m.eventName === 'key').map((m) => [m.key, m.code]), from);
    assert.deepEqual(keys, [['ArrowRight', 'ArrowRight'], ['PageDown', 'PageDown'], [' ', 'Space']]);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('fragments set the app\'s state, forwards and back (statechanged and the state message agree)', async () => {
    const page = await openDeck(b, '', `#/${slideOf('euler')}`);
    const frame = await appFrame(page, b, 'euler');
    const expectState = async (key, deg) => {
      const changed = await waitMessage(page, from, (m, euler) => m.eventName === 'statechanged' && m.state.includes(euler), `euler=${deg.join(',')}`);
      const asked = await receivedCount(page);
      await postToApp(page, JSON.stringify({ namespace: 'hypercam', method: 'state', id: key }));
      const reply = await waitMessage(page, asked, (m) => m.eventName === 'callback' && m.method === 'state');
      assert.equal(reply.id, key);
      assert.deepEqual(reply.result.euler.deg, deg, `${key}: the report's Euler angles`);
      assert.equal(reply.result.state, changed.state, 'statechanged names the state the report is of');
      assert.equal(reply.result.state, await frame.evaluate(() => window.hypercam.canonical()));
    };
    assert.match(keyState('euler', 'free'), /euler=30,-45,20/);
    let from = await receivedCount(page);
    await page.keyboard.press('ArrowRight');
    await expectState('free', [30, -45, 20]);
    from = await receivedCount(page);
    await page.keyboard.press('ArrowRight');
    await waitMessage(page, from, (m) => m.eventName === 'statechanged' && /replay=0\.5/.test(m.state));
    from = await receivedCount(page);
    await page.keyboard.press('ArrowLeft'); // hides the replay fragment: back to "free"
    await expectState('free, again', [30, -45, 20]);
    from = await receivedCount(page);
    await page.keyboard.press('ArrowLeft'); // hides the first fragment: the iframe's own state
    await expectState('lock', [30, -90, 0]);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('the exercise slide: the app marks an answer and the deck hears its verdict (a reveal event); a fragment opens the next exercise', async () => {
    const page = await openDeck(b, '', `#/${1 + LESSONS.length}`);
    await page.evaluate(() => {
      window.answers = [];
      Reveal.on('hypercam:answer', (e) => window.answers.push(e.message));
    });
    let frame = page.frames().find((f) => f.url().startsWith(b.appOrigin) && f.url().includes('ex=quat'));
    for (let t0 = Date.now(); !frame && Date.now() - t0 < 60_000; await new Promise((r) => setTimeout(r, 50))) {
      frame = page.frames().find((f) => f.url().startsWith(b.appOrigin) && f.url().includes('ex=quat'));
    }
    await frame.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 60_000, polling: 50 });
    const quat = cliJson('inspect', 'ex=quat&seed=3&panel=none').exercise;
    await frame.waitForFunction((q) => document.getElementById('exercise-question').textContent === q, quat.question, { timeout: 60_000 });
    // A wrong answer (the identity), then the right one: each arrives with its verdict and the state.
    for (const [text, correct] of [['q=1,0,0,0', false], [quat.answer, true]]) {
      const from = await receivedCount(page);
      const verdict = await frame.evaluate((a) => window.hypercam.answer(a), text);
      const heard = await waitMessage(page, from, (m) => m.eventName === 'answer');
      assert.equal(heard.answer, text);
      assert.deepEqual(heard.verdict, verdict, 'the deck hears the verdict answer() resolved with');
      assert.equal(heard.verdict.correct, correct);
      assert.equal(heard.state, await frame.evaluate(() => window.hypercam.canonical()));
      assert.match(heard.state, /ex=quat&seed=3&/);
    }
    assert.deepEqual((await page.evaluate(() => window.answers)).map((m) => m.verdict.correct), [false, true], 'as reveal events too');
    // The fragment: the next exercise, set by the plugin like any state. The lecturer pressed
    // Hint first: the keyboard is on the card's button, and the deck's key still goes to the deck.
    // (Enter on the focused button, not a click: a click in a cross-site iframe that reveal.js
    // scales can land by the compositor's stale hit test, see pointAtApp.)
    await frame.focus('#exercise-hint');
    await page.keyboard.press('Enter');
    assert.equal(await frame.evaluate(() => document.querySelectorAll('#exercise-hints li').length), 1);
    assert.equal(await frame.evaluate(() => document.activeElement.id), 'exercise-hint');
    const product = cliJson('inspect', 'ex=product&seed=2&panel=none').exercise;
    const from = await receivedCount(page);
    await page.keyboard.press('ArrowRight');
    await waitMessage(page, from, (m) => m.eventName === 'statechanged' && m.state === 'ex=product&seed=2&panel=none');
    await frame.waitForFunction((q) => document.getElementById('exercise-question').textContent === q, product.question, { timeout: 30_000 });
    const wrong = qmul(product.givens.q2, product.givens.q1);
    const verdict = await frame.evaluate((a) => window.hypercam.answer(a), `q=${wrong.join(',')}`);
    assert.equal(verdict.diagnosis, 'product_order');
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('a drag released outside the iframe ends: hovering afterwards does not turn the camera', async () => {
    const page = await openDeck(b, '', `#/${slideOf('matrices')}`);
    const frame = await appFrame(page, b, 'matrices');
    const [x, y] = await worldCentre(page, frame);
    const box = await page.locator('section.present iframe').boundingBox();
    const q0 = await q(frame);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 30, y + 5, { steps: 4 });
    await frame.waitForFunction((q0) => JSON.stringify(window.hypercam.state().q) !== JSON.stringify(q0), q0);
    // Out of the iframe, to the deck's margin below it, and released there.
    await page.mouse.move(x + 30, box.y + box.height + 20, { steps: 4 });
    await page.mouse.up(); // the iframe hears of none of this
    await settle(frame);
    const released = await q(frame);
    // Back over the app with no button held: the first move ends the drag.
    await page.mouse.move(x - 20, y + 5, { steps: 6 });
    await page.mouse.move(x + 60, y - 5, { steps: 6 });
    await settle(frame);
    assert.deepEqual(await q(frame), released, 'q stays put while hovering');
    // And the next drag works as usual.
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 30, y + 5, { steps: 4 });
    await page.mouse.up();
    await frame.waitForFunction((q1) => JSON.stringify(window.hypercam.state().q) !== JSON.stringify(q1), released);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('Esc gives the keyboard back to the deck (and toggles its overview); Tab leaves the iframe', async () => {
    const page = await openDeck(b, '', `#/${slideOf('polar')}`);
    const frame = await appFrame(page, b, 'polar');
    const [x, y] = await worldCentre(page, frame);
    const box = await page.evaluate(() => document.querySelector('section.present iframe').getBoundingClientRect().toJSON());
    await page.mouse.click(x, y);
    assert.equal(await topFocus(page), 'IFRAME');
    assert.deepEqual(await frameFocus(frame), { focused: true, active: 'CANVAS' });
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => document.activeElement.tagName !== 'IFRAME');
    assert.equal((await frameFocus(frame)).focused, false);
    assert.equal(await page.evaluate(() => Reveal.isOverview()), true, 'Esc is reveal\'s overview key');
    await page.keyboard.press('Escape'); // now the deck's own key
    await page.waitForFunction(() => !Reveal.isOverview());
    // The slide animates back from the overview: click once it is where it was.
    await page.waitForFunction((box) => {
      const r = document.querySelector('section.present iframe').getBoundingClientRect();
      return Math.abs(r.x - box.x) < 0.5 && Math.abs(r.y - box.y) < 0.5 && Math.abs(r.width - box.width) < 0.5;
    }, box);

    // The click must reach the app, not the deck's page (see pointAtApp).
    await pointAtApp(page, frame, [x, y]);
    await page.mouse.click(x, y);
    assert.equal(await topFocus(page), 'IFRAME');
    assert.deepEqual(await frameFocus(frame), { focused: true, active: 'CANVAS' }, 'the click gave the app the keyboard');
    // Tab moves on: to the corner link when the app shows it, then out of the iframe.
    const linkShown = await frame.evaluate(() => !document.getElementById('open-full').hidden);
    await page.keyboard.press('Tab');
    if (linkShown) {
      assert.deepEqual(await frameFocus(frame), { focused: true, active: 'A' });
      await page.keyboard.press('Tab');
    }
    await page.waitForFunction(() => document.activeElement.tagName !== 'IFRAME');
    assert.equal((await frameFocus(frame)).focused, false, 'Tab moved the focus out of the app');
    // Many frames later the app has not pulled the focus back.
    const n = await frame.evaluate(() => window.hypercam.frames());
    await page.mouse.move(x + 10, y + 10, { steps: 5 }); // hovering repaints the app
    await frame.waitForFunction((n) => window.hypercam.frames() > n, n);
    assert.notEqual(await topFocus(page), 'IFRAME');
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('messages: non-JSON, bad JSON and other namespaces are ignored; a bad state is answered with an error and a notice', async () => {
    const page = await openDeck(b, '', `#/${slideOf('doublecover')}`);
    const frame = await appFrame(page, b, 'doublecover');
    const before = await frame.evaluate(() => window.hypercam.canonical());
    for (const junk of ['slide:start', '{not json', '{"method":"next"}', JSON.stringify({ namespace: 'other', method: 'set', args: ['q=0,1,0,0'] }),
      JSON.stringify({ namespace: 'hypercam' }), JSON.stringify([1, 2]), 'null', '{}']) {
      await postToApp(page, junk);
    }
    await page.evaluate(() => document.querySelector('section.present iframe').contentWindow.postMessage({ namespace: 'hypercam', method: 'set', args: ['q=0,1,0,0'] }, '*'));
    let from = await receivedCount(page);
    await postToApp(page, JSON.stringify({ namespace: 'hypercam', method: 'set', args: ['lesson=doublecover&q=0,0,0,0'], id: 7 }));
    const error = await waitMessage(page, from, (m) => m.eventName === 'callback' && m.method === 'set');
    assert.equal(error.id, 7);
    assert.match(error.error, /^q: /, 'the error names the key');
    const notice = await frame.evaluate(() => ({ api: window.hypercam.notice(), shown: document.getElementById('notice').hidden ? null : document.getElementById('notice').textContent }));
    assert.match(notice.shown, /bad state .*q: /);
    assert.equal(notice.api, notice.shown);
    assert.equal(await frame.evaluate(() => window.hypercam.canonical()), before, 'no message changed the state');
    // A good one is answered with the canonical state it set, and the notice goes.
    from = await receivedCount(page);
    await postToApp(page, JSON.stringify({ namespace: 'hypercam', method: 'set', args: ['lesson=doublecover&q=0,1,0,0'] }));
    const ok = await waitMessage(page, from, (m) => m.eventName === 'callback' && m.method === 'set');
    assert.equal(ok.error, undefined);
    assert.equal(ok.result, await frame.evaluate(() => window.hypercam.canonical()));
    assert.deepEqual(await q(frame), [0, 1, 0, 0]);
    await frame.waitForFunction(() => document.getElementById('notice').hidden);
    // Unknown methods and bad arguments are answered, not thrown.
    from = await receivedCount(page);
    await postToApp(page, JSON.stringify({ namespace: 'hypercam', method: 'fly' }));
    await postToApp(page, JSON.stringify({ namespace: 'hypercam', method: 'set', args: [42] }));
    const [fly, bad] = [await waitMessage(page, from, (m) => m.method === 'fly'), await waitMessage(page, from, (m) => m.method === 'set')];
    assert.match(fly.error, /unknown method/);
    assert.match(bad.error, /state string/);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('crisp when scaled: the canvas has the pixels the slide gives it on screen, the layout stays in the iframe\'s CSS px', async () => {
    const page = await openDeck(b, '', `#/${slideOf('arcball')}`);
    const frame = await appFrame(page, b, 'arcball');
    const scale = await page.evaluate(() => Reveal.getScale());
    assert.ok(scale > 1.2, `the 1280x720 window scales the 960x540 slide up (${scale})`);
    await frame.waitForFunction((s) => window.devicePixelRatio === s, scale);
    await frame.waitForFunction((s) => {
      const c = document.getElementById('hypercam-canvas');
      return Math.abs(c.width - 640 * s) <= 1 && Math.abs(c.height - 360 * s) <= 1;
    }, scale);
    const shown = await frame.evaluate(() => {
      const r = document.getElementById('hypercam-canvas').getBoundingClientRect();
      return [r.width, r.height];
    });
    assert.ok(Math.abs(shown[0] - 640) < 0.5 && Math.abs(shown[1] - 360) < 0.5, `the canvas covers the iframe: ${shown}`);
    const { views } = await frame.evaluate(() => window.hypercam.layout());
    const right = Math.max(...Object.values(views).map((v) => v.x + v.w));
    assert.ok(right > 600 && right <= 640.5, `the views span the iframe's 640 CSS px (${right})`);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });
});

describe('the example deck with the app\'s wasm arriving 1.5 s late', () => {
  let b;
  before(async () => {
    b = await launchTwoSites({ delayWasmMs: 1500 });
  });
  after(async () => {
    await b?.close();
  });

  test('with preloaded iframes, no focus is taken when the late app starts: ArrowRight advances', async () => {
    const page = await openDeck(b, '&preloadIframes=true');
    const t0 = Date.now();
    const frame = await appFrame(page, b, 'matrices', { drawn: false });
    assert.ok(Date.now() - t0 > 1000, 'the app started after the delay');
    await arrowsStayWithTheDeck(page, frame);
  });

  test('a fragment shown before the app is ready sets its state when the app starts', async () => {
    const page = await openDeck(b, '', `#/${slideOf('slerp')}/0/1`); // the second fragment, shown at once
    assert.deepEqual(await indices(page), { h: slideOf('slerp'), f: 1 });
    const frame = await appFrame(page, b, 'slerp');
    await frame.waitForFunction(() => /way=long/.test(window.hypercam.canonical()), null, { timeout: 15_000 });
    const report = await frame.evaluate(() => window.hypercam.state());
    assert.equal(report.interp.t, 0.25);
    assert.equal(report.interp.way, 'long');
    assert.match(keyState('slerp', 'long-way'), /t=0\.25&way=long/);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });
});
