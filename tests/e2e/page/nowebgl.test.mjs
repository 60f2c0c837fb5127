// Without WebGL (Chromium with --disable-gpu --disable-software-rasterizer) the page explains
// why and shows the picture rendered at build time, instead of a blank page.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { NO_WEBGL_FLAGS, launch } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch({ flags: NO_WEBGL_FLAGS });
});
after(async () => {
  await browser?.close();
});

test('no WebGL2: the explanation, the fallback picture and the state string', async () => {
  const page = await browser.newPage('q=0,0,1,0', { waitReady: false });
  await page.waitForSelector('#nowebgl', { state: 'visible', timeout: 30_000 });
  await page.waitForFunction(() => document.getElementById('fallback').complete);
  const shown = await page.evaluate(() => ({
    webgl2: !!document.createElement('canvas').getContext('webgl2'),
    heading: document.querySelector('#nowebgl h1').textContent,
    imgWidth: document.getElementById('fallback').naturalWidth,
    imgBox: document.getElementById('fallback').getBoundingClientRect().width,
    state: document.getElementById('nowebgl-state').textContent,
    loadingHidden: document.getElementById('loading').hidden,
    canvasHidden: document.getElementById('hypercam-canvas').hidden,
  }));
  shown.ready = await page.evaluate(() => window.hypercam.ready.then(() => 'resolved', (e) => e.message));
  assert.equal(shown.webgl2, false, 'this browser should have no WebGL2');
  assert.match(shown.heading, /WebGL2/);
  assert.ok(shown.imgWidth > 0, 'fallback.png did not load');
  assert.ok(shown.imgBox > 0, 'fallback.png is not shown');
  assert.match(shown.state, /q=0,0,1,0/);
  assert.ok(shown.loadingHidden);
  assert.ok(shown.canvasHidden);
  assert.match(shown.ready, /WebGL2 is not available/);
  assert.deepEqual(page.consoleErrors, []);
  for (const url of page.requests) assert.ok(url.startsWith(browser.origin + '/'), `request to another origin: ${url}`);
  await page.close();
});
