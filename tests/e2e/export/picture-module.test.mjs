// @ts-check
// The picture module (web/picture/: the CLI's renderer and the QR encoder) is a wasm module of
// its own that the first view does not load: the page fetches it on the first png(), Save
// picture, print or Share, once, or when it is idle after its first frame (decision 79). The
// requests are counted; nothing here depends on how fast the machine is.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { focusedPage, launch, settle } from '../support/helpers.mjs';

/** The picture module's files among a page's requests. */
const moduleRequests = (page) => page.requests.filter((u) => /\/pkg\/hypercam_picture(_bg\.wasm|\.js)$/.test(new URL(u).pathname));

let browser;
let prefetching;
before(async () => {
  browser = await launch();
  // The switch the page reads before its scripts run: no prefetch, so a first use is seen.
  await browser.context.addInitScript(() => {
    window['hypercamOptions'] = { prefetch: false };
  });
  prefetching = await launch();
});
after(async () => {
  await browser?.close();
  await prefetching?.close();
});

test('the first view fetches no picture module; the first png() fetches it once, and later ones nothing', async () => {
  const page = await browser.newPage('lesson=euler&model=euler&euler=30,90,0');
  await settle(page);
  assert.ok(page.requests.some((u) => u.endsWith('/pkg/hypercam_web_bg.wasm')), 'the requests are seen (the app\'s wasm is one)');
  assert.deepEqual(moduleRequests(page), [], 'nothing of the picture module before its first use');
  const sides = await page.evaluate(async () => {
    const sizes = [];
    for (const width of [64, 128]) {
      const png = await window.hypercam.png({ width, height: 36 });
      sizes.push(new DataView(png.buffer, png.byteOffset).getUint32(16));
    }
    return sizes;
  });
  assert.deepEqual(sides, [64, 128], 'two pictures, each its size');
  const fetched = moduleRequests(page).map((u) => new URL(u).pathname);
  assert.deepEqual(fetched.sort(), ['/pkg/hypercam_picture.js', '/pkg/hypercam_picture_bg.wasm'], 'its glue and its wasm, once each');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('Share fetches it for its QR code, and draws the code', async () => {
  const page = await focusedPage(browser, 'lesson=doublecover&q=0.5,0.5,0.5,0.5');
  assert.deepEqual(moduleRequests(page), []);
  await page.keyboard.press('l');
  await page.waitForFunction(() => !document.getElementById('share').hidden && !document.getElementById('share-qr').hidden);
  assert.equal(moduleRequests(page).length, 2, 'its glue and its wasm');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a bad png() is refused with its reason, the module loaded or not', async () => {
  const page = await browser.newPage('');
  const first = await page.evaluate(() => window.hypercam.png({ width: 8, height: 8 }).then(() => 'drawn', (e) => e.message));
  assert.match(first, /^png\(\): width 8 is not a whole number of pixels from 16 to 4096/);
  const again = await page.evaluate(() => window.hypercam.png({ width: 16, height: 5000 }).then(() => 'drawn', (e) => e.message));
  assert.match(again, /^png\(\): height 5000 /);
  await page.close();
});

test('by default it is prefetched after the first frame, so the first Save does not wait for it', async () => {
  const page = await prefetching.newPage('lesson=slerp');
  // In the page's own clock: its resource timings (an entry is there once the file is in)
  // against the first frame's time.
  const starts = () => performance.getEntriesByType('resource')
    .filter((e) => /\/pkg\/hypercam_picture(_bg\.wasm|\.js)$/.test(new URL(e.name).pathname)).map((e) => e.startTime);
  await page.waitForFunction(() => performance.getEntriesByType('resource').filter((e) => /\/pkg\/hypercam_picture/.test(e.name)).length === 2, null, { timeout: 60_000, polling: 100 })
    .catch(() => {}); // the assertion below says what came
  const times = await page.evaluate(starts);
  const firstFrame = await page.evaluate(() => window.hypercam.firstFrameMs);
  assert.equal(times.length, 2, 'its glue and its wasm, fetched without being asked for');
  assert.ok(Math.min(...times) >= firstFrame, `fetched from ${Math.min(...times)} ms, the first frame at ${firstFrame} ms`);
  const png = await page.evaluate(async () => (await window.hypercam.png({ width: 32, height: 32 })).length);
  assert.ok(png > 0);
  assert.equal(moduleRequests(page).length, 2, 'its glue and its wasm, once each');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
