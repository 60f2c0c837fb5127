// The app as a guest in other pages (embedded from another site, http://127.0.0.1:P2 in a page
// of http://localhost:P1) and on its own: it takes no focus until pressed, gives its WebGL
// context back (and says so) instead of going blank, and mirrors itself for screen readers.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import { serve } from '../../../scripts/serve.mjs';
import { launch, launchTwoSites, pixelAt, settle } from '../support/helpers.mjs';

/**
 * Host pages on a third server (http://localhost:P3, another site than the app's): each
 * `hostPage(b, body)` writes a page with that body and opens it.
 */
let hostDir;
let hostServer;
let hostPages = 0;
async function hostPage(b, body) {
  if (!hostServer) {
    hostDir = mkdtempSync(join(tmpdir(), 'hypercam-host-'));
    hostServer = await serve({ root: hostDir, port: 0 });
  }
  const name = `host-${++hostPages}.html`;
  writeFileSync(join(hostDir, name), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>host</title>
<link rel="icon" href="data:,"></head><body>${body}</body></html>`);
  const page = await b.context.newPage();
  page.consoleErrors = [];
  page.on('console', (m) => m.type() === 'error' && page.consoleErrors.push(m.text()));
  page.on('pageerror', (e) => page.consoleErrors.push(`pageerror: ${e.message}`));
  await page.goto(`http://localhost:${hostServer.port}/${name}`);
  return page;
}
after(async () => {
  await hostServer?.close();
  if (hostDir) rmSync(hostDir, { recursive: true, force: true });
});

/** The app frames of a page, in document order. */
async function appFrames(page, b, count, timeout = 120_000) {
  const t0 = Date.now();
  for (;;) {
    const frames = page.frames().filter((f) => f.url().startsWith(b.appOrigin));
    if (frames.length >= count) return frames;
    if (Date.now() - t0 > timeout) throw new Error(`${frames.length} of ${count} app frames loaded`);
    await new Promise((r) => setTimeout(r, 50));
  }
}

const started = (frame) => frame.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 120_000, polling: 100 });

describe('embedded from another site', () => {
  let b;
  before(async () => {
    b = await launchTwoSites({ delayWasmMs: 1500 });
  });
  after(async () => {
    await b?.close();
  });

  test('a page with a text field focused keeps it while the app loads (late) and starts', async () => {
    const page = await hostPage(b, `<label>Notes <input id="notes"></label>
      <iframe id="app" width="640" height="360" src="${b.appOrigin}/index.html#lesson=euler&model=euler&euler=30,-90,0"></iframe>`);
    await page.focus('#notes');
    await page.keyboard.type('before ');
    const [frame] = await appFrames(page, b, 1);
    await started(frame);
    await settle(frame);
    assert.equal(await page.evaluate(() => document.activeElement.id), 'notes');
    await page.keyboard.type('after');
    assert.equal(await page.inputValue('#notes'), 'before after');
    assert.equal(await frame.evaluate(() => document.hasFocus()), false);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('17 views on one page: the ones whose WebGL context the browser took say so; a click brings one back with its state', async () => {
    const n = 17;
    const states = Array.from({ length: n }, (_, i) => `q=${Math.cos(i / 10)},0,${Math.sin(i / 10)},0`);
    const page = await hostPage(b, `<style>body{margin:0;display:flex;flex-wrap:wrap}iframe{width:250px;height:140px;border:0}</style>`
      + states.map((s) => `<iframe src="${b.appOrigin}/index.html#${s}"></iframe>`).join(''));
    const frames = await appFrames(page, b, n);
    // Each view either draws or is paused; Chromium keeps 16 contexts, so one or more are lost.
    const status = () => Promise.all(frames.map((f) => f.evaluate(() => window.hypercam && (window.hypercam.paused() || (window.hypercam.frames() > 0 ? 'drawn' : null)))));
    const t0 = Date.now();
    let seen;
    // The 17th context takes one away from an older view, whose 'webglcontextlost' may come a
    // little after the 17th drew: wait for every view to draw or say it is paused, and a loss.
    while ((seen = await status()).some((s) => s === null) || !seen.includes('lost')) {
      if (Date.now() - t0 > 120_000) throw new Error(`not all views settled: ${seen}`);
      await new Promise((r) => setTimeout(r, 200));
    }
    const lost = seen.map((s, i) => (s === 'lost' ? i : -1)).filter((i) => i >= 0);
    assert.ok(lost.length >= 1 && seen.filter((s) => s === 'drawn').length <= 16, `views: ${seen}`);
    for (const i of lost) {
      const shown = await frames[i].evaluate(() => {
        const p = document.getElementById('paused');
        return { hidden: p.hidden, text: p.textContent.trim(), canonical: window.hypercam.canonical() };
      });
      assert.equal(shown.hidden, false);
      assert.match(shown.text, /paused by the browser; click to resume/);
      // set() says so rather than pretend it drew.
      const error = await frames[i].evaluate(() => window.hypercam.set('q=0,1,0,0').then(() => null, (e) => e.message));
      assert.match(error, /paused/);
    }
    const i = lost[0];
    const before = await frames[i].evaluate(() => window.hypercam.canonical());
    assert.ok(before !== '' || i === 0, 'the paused view still knows its state');
    const box = await page.locator('iframe').nth(i).boundingBox();
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await frames[i].waitForFunction(() => window.hypercam.paused() === null && document.getElementById('paused').hidden, null, { timeout: 30_000 });
    await settle(frames[i]);
    assert.equal(await frames[i].evaluate(() => window.hypercam.canonical()), before, 'it came back with its state');
    assert.equal(await frames[i].evaluate(() => window.hypercam.set('q=0,1,0,0').then(() => 'drawn')), 'drawn');
    assert.deepEqual(page.consoleErrors.filter((e) => !/Too many active WebGL contexts/.test(e)), []);
    await page.close();
  });
});

describe('embedded, released while off-screen', () => {
  let b;
  before(async () => {
    b = await launchTwoSites();
  });
  after(async () => {
    await b?.close();
  });

  test('a view scrolled out of sight gives its context back and resumes with its state when it is in sight again', async () => {
    const page = await hostPage(b, `<iframe width="640" height="360" src="${b.appOrigin}/index.html?offscreen-release=200#lesson=polar&model=polar&polar=40,90,5"></iframe>
      <div style="height: 3000px"></div>`);
    const [frame] = await appFrames(page, b, 1);
    await started(frame);
    const before = await frame.evaluate(() => window.hypercam.canonical());
    await page.evaluate(() => window.scrollTo(0, 2000));
    await frame.waitForFunction(() => window.hypercam.paused() === 'offscreen', null, { timeout: 30_000, polling: 100 });
    assert.equal(await frame.evaluate(() => document.getElementById('hypercam-canvas').getContext('webgl2').isContextLost()), true, 'the context was given back');
    await page.evaluate(() => window.scrollTo(0, 0));
    await frame.waitForFunction(() => window.hypercam.paused() === null, null, { timeout: 30_000, polling: 100 });
    await settle(frame);
    assert.equal(await frame.evaluate(() => window.hypercam.canonical()), before);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });
});

describe('on its own page', () => {
  let browser;
  before(async () => {
    browser = await launch();
  });
  after(async () => {
    await browser?.close();
  });

  test('the app takes no focus on load, and takes it on a press in its canvas', async () => {
    const page = await browser.newPage('lesson=euler&model=euler&euler=30,-90,0');
    await page.evaluate(() => window.hypercam.set('lesson=euler&model=euler&euler=30,-45,0'));
    assert.equal(await page.evaluate(() => document.activeElement.tagName), 'BODY');
    const { world } = (await page.evaluate(() => window.hypercam.layout())).views;
    await page.mouse.click(world.x + world.w / 2, world.y + world.h / 2);
    assert.equal(await page.evaluate(() => document.activeElement.id), 'hypercam-canvas');
    // eframe's text input is out of the tab order (it would hand the focus straight back).
    assert.equal(await page.evaluate(() => document.querySelector('#hypercam-canvas + input').tabIndex), -1);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('a lost WebGL context pauses the view, which keeps its state; the restored context resumes it', async () => {
    const page = await browser.newPage('lesson=euler&model=euler&euler=30,-45,0');
    const before = await page.evaluate(() => window.hypercam.canonical());
    await page.evaluate(() => {
      window.loseContext = document.getElementById('hypercam-canvas').getContext('webgl2').getExtension('WEBGL_lose_context');
      window.loseContext.loseContext();
    });
    await page.waitForFunction(() => window.hypercam.paused() === 'lost');
    const shown = await page.evaluate(() => ({
      paused: document.getElementById('paused').hidden ? null : document.getElementById('paused').textContent.trim(),
      panic: document.getElementById('panic').hidden,
    }));
    assert.equal(shown.paused, 'This view was paused by the browser; click to resume');
    assert.equal(shown.panic, true, 'no panic shown');
    assert.match(await page.evaluate(() => window.hypercam.set('q=0,1,0,0').then(() => 'drawn', (e) => e.message)), /paused/, 'set() does not pretend it drew');
    await page.evaluate(() => window.loseContext.restoreContext());
    await page.waitForFunction(() => window.hypercam.paused() === null && document.getElementById('paused').hidden);
    assert.equal(await page.evaluate(() => window.hypercam.canonical()), before);
    assert.equal(await page.evaluate(() => window.hypercam.set('lesson=euler&model=euler&euler=30,-90,0').then(() => window.hypercam.state().euler.deg)).then(String), '30,-90,0');
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('the GPU process crashing loses the context too: the view comes back drawn, with its state', async () => {
    const page = await browser.newPage('lesson=euler&model=euler&euler=30,-45,0');
    const before = await page.evaluate(() => window.hypercam.canonical());
    const w = (await page.evaluate(() => window.hypercam.layout())).views.world;
    const centre = [Math.floor(w.x + w.w / 2), Math.floor(w.y + w.h / 2)];
    const drawn = await pixelAt(page, ...centre);
    await page.evaluate(() => {
      window.contextEvents = [];
      const c = document.getElementById('hypercam-canvas');
      for (const e of ['webglcontextlost', 'webglcontextrestored']) c.addEventListener(e, () => window.contextEvents.push(e));
    });
    const frames = await page.evaluate(() => window.hypercam.frames());
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Browser.crashGpuProcess');
    await page.waitForFunction(() => window.contextEvents.includes('webglcontextlost'), null, { timeout: 15_000 });
    // Paused and resumed on the restore (at once here), drawing again with the same state.
    await page.waitForFunction((n) => window.hypercam.paused() === null && window.hypercam.frames() > n, frames, { timeout: 15_000 });
    await settle(page);
    assert.equal(await page.evaluate(() => window.hypercam.canonical()), before);
    assert.deepEqual(await pixelAt(page, ...centre), drawn, 'the same picture, not a blank canvas');
    assert.equal(await page.evaluate(() => document.getElementById('panic').hidden), true);
    await page.close();
  });

  test('the screen-reader mirror says the lesson and the numbers panel, in a polite live region', async () => {
    const page = await browser.newPage('lesson=doublecover&q=0.5,0.5,0.5,0.5');
    const rows = await page.evaluate(() => window.hypercam.numbers());
    await page.waitForFunction((n) => document.querySelectorAll('#sr-numbers dt').length === n, rows.length);
    const mirror = await page.evaluate(() => {
      const m = document.getElementById('sr-mirror');
      const dts = [...m.querySelectorAll('dt')].map((e) => e.textContent);
      const dds = [...m.querySelectorAll('dd')].map((e) => e.textContent);
      return { live: m.getAttribute('aria-live'), title: m.querySelector('h2').textContent, text: m.querySelector('p').textContent, rows: dts.map((d, i) => [d, dds[i]]), width: m.getBoundingClientRect().width };
    });
    assert.equal(mirror.live, 'polite');
    assert.match(mirror.title, /q and −q/);
    assert.ok(mirror.text.length > 40, mirror.text);
    assert.deepEqual(mirror.rows, rows);
    assert.ok(mirror.width <= 1, 'visually hidden');
    // It follows the state (within half a second).
    await page.evaluate(() => window.hypercam.set('lesson=doublecover&q=0,1,0,0'));
    const next = await page.evaluate(() => window.hypercam.numbers());
    await page.waitForFunction((rows) => {
      const dds = [...document.querySelectorAll('#sr-numbers dd')].map((e) => e.textContent);
      return JSON.stringify(dds) === JSON.stringify(rows.map((r) => r[1]));
    }, next);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });

  test('with the panel hidden (panel=none), a corner link opens the full app in this state', async () => {
    const page = await browser.newPage('lesson=euler&model=euler&euler=30,-45,0&panel=none');
    await settle(page);
    const { panel, canonical } = await page.evaluate(() => ({ panel: window.hypercam.layout().panel, canonical: window.hypercam.canonical() }));
    const link = await page.evaluate(() => {
      const a = document.getElementById('open-full');
      return { hidden: a.hidden, href: a.href, target: a.target, rel: a.rel, text: a.textContent, rect: a.getBoundingClientRect().toJSON() };
    });
    // The app's resolved panel mode (layout().panel); an app without it: the state's panel= key.
    assert.equal(panel === undefined ? /(^|&)panel=none(&|$)/.test(canonical) : panel === 'none', true, `panel ${panel}, state ${canonical}`);
    assert.equal(link.hidden, false);
    assert.equal(link.text, 'Open in Hypercam ↗');
    assert.equal(link.target, '_blank');
    assert.match(link.rel, /noopener/);
    const url = new URL(link.href);
    assert.equal(url.origin + url.pathname, browser.origin + '/');
    const state = decodeURI(url.hash.slice(1));
    assert.equal(state, canonical.split('&').filter((kv) => !kv.startsWith('panel=')).join('&'), 'the current state, without panel=');
    assert.match(state, /euler=30,-45,0/);
    assert.ok(link.rect.width < 200 && link.rect.height < 30, `small: ${JSON.stringify(link.rect)}`);
    // With the panel back, the link goes.
    await page.evaluate(() => window.hypercam.set('lesson=euler&model=euler&euler=30,-45,0'));
    await page.waitForFunction(() => document.getElementById('open-full').hidden);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });
});
