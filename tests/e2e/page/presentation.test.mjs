// How the page shows a state (views=, panel=, scale=) at the sizes of a slide's iframe: the
// views fill the frame, the controls stay out of their way (a drawer behind a button, or none),
// a resize gives the layout of a fresh load, and the drawer's controls work.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, layout, lessonRegistry, ready, settle, state, watch } from '../support/helpers.mjs';

const lessons = lessonRegistry();

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

/** Opens the app with `hash` in a page of `size` CSS px. */
async function open(hash, size) {
  const page = watch(await browser.context.newPage());
  await page.setViewportSize(size);
  await page.goto(`${browser.origin}/#${hash}`);
  await ready(page);
  await settle(page);
  return page;
}

/** The share of the page the views cover (their union: insets and overlays lie on a view). */
function viewShare(l, { width, height }) {
  // A coarse raster of the page, 2 px cells: exact enough, and no union-of-rectangles algebra.
  const cell = 2;
  let covered = 0;
  let total = 0;
  const rects = Object.values(l.views);
  for (let y = cell / 2; y < height; y += cell) {
    for (let x = cell / 2; x < width; x += cell) {
      total++;
      if (rects.some((r) => x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h)) covered++;
    }
  }
  return covered / total;
}

const SIZES = [
  { width: 800, height: 450 },
  { width: 640, height: 360 },
  { width: 480, height: 270 },
];
const STATES = ['', ...lessons.map((l) => l.state)];

for (const size of SIZES) {
  test(`at ${size.width}x${size.height} the views fill the frame: panel=none and the default`, async () => {
    for (const [panel, min, mode] of [['&panel=none', 0.95, 'none'], ['', 0.85, 'closed']]) {
      for (const s of STATES) {
        const hash = (s + panel).replace(/^&/, '');
        const page = await open(hash, size);
        const l = await layout(page);
        assert.equal(l.panel, mode, `${hash}: the panel`);
        const share = viewShare(l, size);
        assert.ok(share >= min, `${hash} at ${size.width}x${size.height}: the views cover ${(100 * share).toFixed(1)}% (at least ${100 * min}%)`);
        assert.equal(await page.evaluate(() => window.hypercam.notice()), '', hash);
        assert.deepEqual(page.consoleErrors, [], hash);
        await page.close();
      }
    }
  });
}

test('the panel is open by default on a page of 960x600 or more, and panel= overrides it', async () => {
  for (const [hash, size, mode] of [
    ['', { width: 1280, height: 720 }, 'open'],
    ['', { width: 960, height: 600 }, 'open'],
    ['', { width: 959, height: 720 }, 'closed'],
    ['panel=closed', { width: 1280, height: 720 }, 'closed'],
    ['panel=none', { width: 1280, height: 720 }, 'none'],
    ['panel=open', { width: 640, height: 360 }, 'open'],
  ]) {
    const page = await open(hash, size);
    const l = await layout(page);
    assert.equal(l.panel, mode, `${hash} at ${size.width}x${size.height}`);
    if (mode === 'closed') assert.ok(l.buttons.controls, 'the closed panel has its button');
    else assert.equal(l.buttons.controls, undefined, `${mode}: no controls button`);
    // A size-dependent default is not printed: the same URL opens well in a tab and on a slide.
    assert.equal((await state(page)).state, hash);
    await page.close();
  }
});

test('resizing to a size gives the layout of a fresh load at that size', async () => {
  const hash = lessons.find((l) => l.name === 'euler').state;
  const page = await open(hash, { width: 1280, height: 720 });
  assert.equal((await layout(page)).panel, 'open');
  for (const size of [...SIZES, { width: 1280, height: 720 }, { width: 400, height: 700 }]) {
    await page.setViewportSize(size);
    await page.waitForFunction(([w, h]) => {
      const l = window.hypercam.layout();
      const right = Math.max(...Object.values(l.views).map((v) => v.x + v.w));
      const bottom = Math.max(...Object.values(l.views).map((v) => v.y + v.h));
      return Math.abs(right - w) < 1 && Math.abs(bottom - h) < 1;
    }, [size.width, size.height], { timeout: 10_000, polling: 50 });
    await settle(page);
    const resized = await layout(page);
    const fresh = await open(hash, size);
    const loaded = await layout(fresh);
    assert.deepEqual(resized.views, loaded.views, `at ${size.width}x${size.height}`);
    assert.equal(resized.panel, loaded.panel);
    await fresh.close();
  }
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('the closed panel opens as a drawer over the views, and its controls work', async () => {
  const hash = lessons.find((l) => l.name === 'doublecover').state;
  const page = await open(hash, { width: 800, height: 450 });
  const before = await layout(page);
  assert.equal(before.panel, 'closed');
  assert.equal(before.buttons['play-turn'], undefined, 'the lesson panel is not shown yet');
  const click = async (r) => {
    await page.mouse.click(r.x + r.w / 2, r.y + r.h / 2);
    await settle(page);
  };
  await click(before.buttons.controls);
  const opened = await layout(page);
  assert.ok(opened.buttons['play-turn'], 'the drawer shows the lesson panel');
  assert.deepEqual(opened.views, before.views, 'the drawer lies over the views, which keep their places');
  // Its Play button plays the turn.
  await page.mouse.click(opened.buttons['play-turn'].x + 5, opened.buttons['play-turn'].y + 5);
  await page.waitForFunction(() => window.hypercam.state().doublecover.turn_deg > 0, null, { timeout: 10_000 });
  // Pause (the button is narrower now: click where it is this frame).
  const pause = (await layout(page)).buttons['play-turn'];
  await page.mouse.click(pause.x + 5, pause.y + 5);
  await settle(page);
  await click((await layout(page)).buttons.controls); // close
  assert.equal((await layout(page)).buttons['play-turn'], undefined);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('scale= makes the page\'s text and views larger: layout() stays in CSS px', async () => {
  const size = { width: 1280, height: 720 };
  const one = await open('panel=none', size);
  const two = await open('panel=none&scale=2', size);
  const [a, b] = [await layout(one), await layout(two)];
  assert.equal(b.zoom, 2);
  // The views fill the same page either way; only text, lines, markers (and the inset's margin) grow.
  for (const name of ['world', 'hypersphere']) assert.deepEqual(b.views[name], a.views[name], name);
  assert.ok(Math.abs(b.arcball.radius - a.arcball.radius) < 1);
  // The open panel at scale 2 is twice as wide as at scale 1.
  const p1 = await open('panel=open', size);
  const p2 = await open('panel=open&scale=2', size);
  const [w1, w2] = [(await layout(p1)).views.world.x, (await layout(p2)).views.world.x];
  assert.ok(Math.abs(w2 - 2 * w1) < 4, `the panel: ${w1} px at scale 1, ${w2} px at scale 2`);
  for (const p of [one, two, p1, p2]) {
    assert.deepEqual(p.consoleErrors, []);
    await p.close();
  }
});
