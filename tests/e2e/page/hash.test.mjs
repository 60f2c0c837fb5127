// The URL hash is the user's: a navigation always wins over the page's own writes (also while
// an animation changes the state every frame), the notice is about the latest navigation, and
// set() resolves with what was drawn.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { launch, layout, settle, state, watch } from '../support/helpers.mjs';
import { circlePoint } from '../support/gl-frames.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const LESSON = 'lesson=doublecover&q=0.5,0.5,0.5,0.5';

async function play(page) {
  const b = (await layout(page)).buttons['play-turn'];
  await page.mouse.click(b.x + 5, b.y + 5);
  await page.waitForFunction(() => window.hypercam.state().doublecover.turn_deg > 0, null, { timeout: 10_000 });
}

test('while the turn plays, every hash the user goes to is drawn and stays', async () => {
  const page = await browser.newPage(LESSON);
  await settle(page);
  for (let i = 1; i <= 12; i++) {
    await play(page);
    await page.waitForTimeout(40 + ((i * 37) % 230)); // land anywhere in the page's 250 ms write interval
    const target = `${LESSON}&fov=${30 + i}`;
    await page.evaluate((t) => { location.hash = t; }, target);
    await page.waitForFunction((t) => window.hypercam.state().state === t, target, { timeout: 10_000 });
    await page.waitForTimeout(300); // longer than the write interval: the page's writes must not undo it
    assert.equal(decodeURIComponent(await page.evaluate(() => location.hash.slice(1))), target, `navigation ${i}`);
    assert.equal((await state(page)).state, target);
  }
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('fifty hash changes, one per frame: the last one is drawn', async () => {
  const page = await browser.newPage(LESSON);
  await settle(page);
  await play(page);
  const last = await page.evaluate((base) => new Promise((resolve) => {
    let i = 0;
    const step = () => {
      i++;
      location.hash = `${base}&fov=${20 + i}`;
      if (i < 50) requestAnimationFrame(step);
      else resolve(location.hash.slice(1));
    };
    requestAnimationFrame(step);
  }), LESSON);
  await page.waitForFunction((t) => window.hypercam.state().state === t, last, { timeout: 10_000 });
  await settle(page);
  await page.waitForTimeout(300);
  assert.equal((await state(page)).state, `${LESSON}&fov=70`);
  assert.equal(await page.evaluate(() => location.hash.slice(1)), `${LESSON}&fov=70`);
  await page.close();
});

test('the notice is about the latest navigation', async () => {
  const page = await browser.newPage('q=0,0,1,0');
  await settle(page);
  const notice = () => page.evaluate(() => window.hypercam.notice());
  // A good hash, then a bad one, in the same frame: the bad one's error stays.
  await page.evaluate(() => {
    location.hash = 'q=0,1,0,0';
    setTimeout(() => { location.hash = 'q=0,0,0,0'; }, 0);
  });
  await page.waitForFunction(() => /q:/.test(window.hypercam.notice()), null, { timeout: 10_000 });
  await settle(page);
  await page.waitForTimeout(300);
  assert.match(await notice(), /q: a zero quaternion/);
  assert.ok(await page.evaluate(() => !document.getElementById('notice').hidden), 'shown in the page');
  // Back to the state on screen: the notice goes.
  const shown = (await state(page)).state;
  await page.evaluate((s) => { location.hash = s; }, shown);
  await page.waitForFunction(() => window.hypercam.notice() === '', null, { timeout: 10_000 });
  assert.ok(await page.evaluate(() => document.getElementById('notice').hidden));
  await page.close();
});

test('a bad state at load is said in the page too when the panel is not open', async () => {
  // The state is refused as a whole (panel= with it): the panel is then the page size's
  // default, closed on a slide's 800x450, open on 1280x720, where the app's panel says it.
  for (const [size, inPage] of [[{ width: 800, height: 450 }, true], [{ width: 1280, height: 720 }, false]]) {
    const page = await browser.context.newPage();
    await page.setViewportSize(size);
    await page.goto(`${browser.origin}/#q=0,0,0,0&panel=none`);
    await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 30_000 });
    await settle(page);
    const seen = await page.evaluate(() => ({ text: document.getElementById('notice').textContent, hidden: document.getElementById('notice').hidden }));
    const what = `${size.width}x${size.height}`;
    if (inPage) {
      assert.ok(!seen.hidden && /q: a zero quaternion/.test(seen.text), `${what}: ${JSON.stringify(seen)}`);
    } else {
      assert.ok(seen.hidden, `${what}: the open panel says it (not twice)`);
      assert.match(await page.evaluate(() => window.hypercam.notice()), /q: a zero quaternion/);
    }
    await page.close();
  }
});

test('set() resolves with the report of the state it drew', async () => {
  const page = await browser.newPage('');
  await settle(page);
  const report = await page.evaluate(() => window.hypercam.set('q=0,0,1,0&fov=45'));
  assert.equal(report.state, 'q=0,0,1,0&fov=45');
  assert.deepEqual(report.q, [0, 0, 1, 0]);
  await page.close();
});

/**
 * Records the page's `history.replaceState` calls in `window.__hashWrites`, each with the page's
 * time (`failFirst`: the first one throws, as Safari's does over its limit).
 */
function countHashWrites({ failFirst }) {
  const original = history.replaceState.bind(history);
  window.__hashWrites = [];
  history.replaceState = (...args) => {
    window.__hashWrites.push(performance.now());
    if (failFirst && window.__hashWrites.length === 1) throw new DOMException('Attempt to use history.replaceState() more than 100 times per 30 seconds', 'SecurityError');
    return original(...args);
  };
}

// Time is the subject here: these pages run on a clock the test drives (Playwright's, for the
// whole page: its timers, its animation frames and so eframe's frames, performance.now()), so
// what is asserted is what the page decides at each moment of its own time, however slow the
// machine. The rule itself, to the millisecond: tests/node/hash-schedule.test.mjs.
describe('the hash write schedule, on a clock the test drives', () => {
  let clocked;
  before(async () => {
    clocked = await launch();
    await clocked.context.clock.install();
  });
  after(async () => {
    await clocked?.close();
  });

  /** Lets `ms` of the page's time pass: its timers and frames run in order. */
  const pass = (ms) => clocked.context.clock.runFor(ms);
  const now = (page) => page.evaluate(() => performance.now());
  const writes = (page) => page.evaluate(() => window.__hashWrites);

  /**
   * A page at `hash`, drawn, that records its hash writes (`countHashWrites`); its time then
   * stops and moves only by pass(). With `holdNavigations`, a hashchange listener that runs
   * before the page's (registered first) holds back each navigation while `__holding` is set:
   * the page hears of it when the test dispatches it again.
   */
  async function clockedPage(hash, { failFirst, holdNavigations = false }) {
    await clocked.context.clock.resume(); // time flows while the page loads
    const page = watch(await clocked.context.newPage());
    await page.addInitScript(countHashWrites, { failFirst });
    if (holdNavigations) {
      await page.addInitScript(() => {
        window.__held = [];
        window.addEventListener('hashchange', (e) => {
          if (!window.__holding) return;
          e.stopImmediatePropagation();
          window.__held.push([e.oldURL, e.newURL]);
        });
      });
    }
    await page.goto(`${clocked.origin}/#${hash}`);
    await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 60_000 });
    await settle(page);
    await clocked.context.clock.pauseAt(await page.evaluate(() => Date.now() + 1000));
    await pass(1000); // the state at rest, its last write long ago
    return page;
  }

  test('a drag writes the hash at once, then once a second, and its end state when it has rested 250 ms', async () => {
    const page = await clockedPage('q=1,0,0,0', { failFirst: false });
    const before = (await writes(page)).length;
    const { world } = (await layout(page)).views;
    const c = { x: world.x + world.w / 2, y: world.y + world.h / 2 };
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    await pass(20);
    // 125 moves, one every 20 ms of the page's time: a drag of 2.5 s.
    let firstMove = 0;
    let lastMove = 0;
    for (let i = 1; i <= 125; i++) {
      const p = circlePoint(c, 80, i, 60);
      await page.mouse.move(p.x, p.y);
      if (i === 1) firstMove = await now(page);
      if (i === 125) lastMove = await now(page);
      await pass(20);
    }
    await page.mouse.up();
    await pass(3000);
    const all = (await writes(page)).slice(before);
    const during = all.filter((t) => t <= lastMove + 20);
    // A frame (16.7 ms) and a move (20 ms) are the page's steps: a change is seen within them.
    const STEP = 40;
    assert.equal(during.length, 3, `during the drag: at its start and a second and two seconds later (${all.map((t) => (t - firstMove).toFixed(0))})`);
    assert.ok(during[0] - firstMove >= 0 && during[0] - firstMove <= STEP, 'the first change after a rest at once');
    for (const i of [1, 2]) {
      const gap = during[i] - during[i - 1];
      assert.ok(gap >= 1000 && gap <= 1000 + STEP, `a second after the change after the last write (${gap.toFixed(0)} ms)`);
    }
    assert.equal(all.length, 4, 'and once more, when it stops');
    const rested = all[3] - lastMove;
    assert.ok(rested >= 250 && rested <= 250 + STEP, `the end state 250 ms after the last change (${rested.toFixed(0)} ms)`);
    const { state: drawn } = await state(page);
    assert.notEqual(drawn, 'q=1,0,0,0', 'the drag turned the camera');
    assert.equal(decodeURIComponent(await page.evaluate(() => location.hash.slice(1))), drawn, 'the hash is the state drawn');

    // A click-like change long after the last write reaches the URL at once: by a timer of
    // 0 ms after the frame that drew it (set() resolves then; the fake clock, as browsers do,
    // runs a 0 ms timer 1 ms later).
    await page.evaluate(() => {
      window.hypercam.set('q=0,1,0,0').then(() => { window.__drawnAt = performance.now(); });
    });
    await pass(40);
    const [drawnAt, hash, last] = await page.evaluate(() => [window.__drawnAt, location.hash, window.__hashWrites.at(-1)]);
    assert.equal(hash, '#q=0,1,0,0');
    assert.ok(last - drawnAt >= 0 && last - drawnAt <= 1, `written at the time of the frame that drew it (${last - drawnAt} ms after)`);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('a navigation whose hashchange is late (a busy page) is not written over, and a bad one stays as typed', async () => {
    const page = await clockedPage('q=0,0,1,0', { failFirst: false, holdNavigations: true });
    // The page hears of the next navigation only when the test says so: meanwhile a state set
    // from a script changes the state, and the page would write it.
    await page.evaluate(() => {
      window.__holding = true;
      location.hash = 'q=0,0,0,0';
    });
    await page.waitForFunction(() => window.__held.length === 1);
    await page.evaluate(() => { window.hypercam.set('q=0,1,0,0&fov=50'); });
    await pass(2000);
    assert.equal(await page.evaluate(() => window.hypercam.canonical()), 'q=0,1,0,0&fov=50', 'the set() state is drawn');
    assert.equal(await page.evaluate(() => location.hash), '#q=0,0,0,0', 'the user\'s navigation, not yet heard of, is not written over');
    // Its hashchange arrives: the bad state is refused, and stays in the address bar as typed.
    await page.evaluate(() => {
      window.__holding = false;
      const [oldURL, newURL] = window.__held[0];
      window.dispatchEvent(new HashChangeEvent('hashchange', { oldURL, newURL }));
    });
    await pass(2000);
    assert.match(await page.evaluate(() => window.hypercam.notice()), /Bad state in the URL \(q: a zero quaternion/);
    assert.equal(await page.evaluate(() => location.hash), '#q=0,0,0,0', 'as typed, to be fixed');
    assert.equal(await page.evaluate(() => window.hypercam.canonical()), 'q=0,1,0,0&fov=50');
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('a hash write the browser refuses (Safari over its limit) is made again a second later', async () => {
    // A hash in canonical form: the page has nothing to write at the start.
    const page = await clockedPage('q=0,0,1,0', { failFirst: true });
    assert.deepEqual(await writes(page), []);
    await page.evaluate(() => { window.hypercam.set('q=0,1,0,0'); });
    await pass(40);
    assert.equal((await writes(page)).length, 1, 'written at once');
    assert.equal(await page.evaluate(() => location.hash), '#q=0,0,1,0', 'and refused');
    await pass(1000);
    const all = await writes(page);
    assert.equal(all.length, 2, 'made again');
    assert.equal(all[1] - all[0], 1000, 'a second later');
    assert.equal(await page.evaluate(() => location.hash), '#q=0,1,0,0');
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });
});
