// The URL hash is the user's: a navigation always wins over the page's own writes (also while
// an animation changes the state every frame), the notice is about the latest navigation, and
// set() resolves with what was drawn.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, layout, settle, state, watch } from '../support/helpers.mjs';
import { circleFor } from '../support/gl-frames.mjs';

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

/** Counts the page's `history.replaceState` calls in `window.__hashWrites` (`failFirst`: the first one throws, as Safari's does over its limit). */
function countHashWrites({ failFirst }) {
  const original = history.replaceState.bind(history);
  window.__hashWrites = 0;
  history.replaceState = (...args) => {
    window.__hashWrites++;
    if (failFirst && window.__hashWrites === 1) throw new DOMException('Attempt to use history.replaceState() more than 100 times per 30 seconds', 'SecurityError');
    return original(...args);
  };
}

/** A page at `hash` that counts its hash writes (`countHashWrites`), drawn and settled, its errors watched. */
async function countingPage(hash, { failFirst }) {
  const page = watch(await browser.context.newPage());
  await page.addInitScript(countHashWrites, { failFirst });
  await page.goto(`${browser.origin}/#${hash}`);
  await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 30_000 });
  await settle(page);
  await page.waitForTimeout(400);
  return page;
}

/** A drag of `ms` in the world view, a move every 20 ms (as fast as a hand); returns the moves made. */
async function dragFor(page, ms) {
  const { world } = (await layout(page)).views;
  const c = { x: world.x + world.w / 2, y: world.y + world.h / 2 };
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  const moves = await circleFor(page, c, 80, ms, { pauseMs: 20 });
  await page.mouse.up();
  return moves;
}

test('a drag writes the hash about once a second, and its end state 250 ms after it stops', async () => {
  const page = await countingPage('q=1,0,0,0', { failFirst: false });
  const before = await page.evaluate(() => window.__hashWrites);
  const moves = await dragFor(page, 3000);
  const during = (await page.evaluate(() => window.__hashWrites)) - before;
  // 3 s of dragging: a write at its start and one a second after (a 250 ms throttle made 12).
  assert.ok(during >= 2 && during <= 5, `${during} writes in a 3 s drag of ${moves} moves`);
  await settle(page);
  await page.waitForTimeout(400);
  const { state: drawn } = await state(page);
  assert.notEqual(drawn, 'q=1,0,0,0', 'the drag turned the camera');
  assert.equal(decodeURIComponent(await page.evaluate(() => location.hash.slice(1))), drawn, 'the hash is the state drawn');
  // A click-like change long after the last write reaches the URL at once.
  // From the frame that drew it (set() resolves then), not from the call: a frame on SwiftShader takes 100 ms or more.
  const took = await page.evaluate(async () => {
    await window.hypercam.set('q=0,1,0,0');
    const drawn = performance.now();
    while (location.hash !== '#q=0,1,0,0') await new Promise((r) => setTimeout(r, 5));
    return performance.now() - drawn;
  });
  assert.ok(took < 150, `the hash followed the drawn set() in ${took.toFixed(0)} ms`);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a hash write the browser refuses (Safari over its limit) is made again a second later', async () => {
  const page = await countingPage('q=1,0,0,0', { failFirst: true });
  await page.evaluate(() => window.hypercam.set('q=0,0,1,0'));
  await page.waitForFunction(() => location.hash === '#q=0,0,1,0', null, { timeout: 5_000 });
  assert.ok((await page.evaluate(() => window.__hashWrites)) >= 2, 'the refused write was made again');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
