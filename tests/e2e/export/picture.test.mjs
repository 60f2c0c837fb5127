// @ts-check
// Save picture, png() and print: the page's picture is the CLI's, byte for byte (the wasm
// carries the same tiny-skia renderer); the S key and the panel's button download it named
// after the lesson; Ctrl+P reaches the browser's print with a handout of the picture, the
// state, the lesson's text and the numbers; Ctrl+S is left to the browser.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { after, before, test } from 'node:test';
import { cliPng, decodePng, focusedPage, launch, layout, settle } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
  // Before the page's own scripts: a keydown listener that runs first and reads, once the
  // event is through, whether anyone (the page, eframe) prevented the browser's default.
  await browser.context.addInitScript(() => {
    window['keys'] = [];
    window.addEventListener('keydown', (e) => setTimeout(() => window['keys'].push([e.key, e.defaultPrevented]), 0), true);
  });
});
after(async () => {
  await browser?.close();
});

/** png() in the page, as a Buffer (and the canonical state it drew). */
async function pagePng(page, options) {
  const { bytes, canonical } = await page.evaluate(async (o) => {
    const png = await window.hypercam.png(o);
    return { bytes: Array.from(png), canonical: window.hypercam.canonical(), isArray: png instanceof Uint8Array };
  }, options);
  return { png: Buffer.from(bytes), canonical };
}

/** How many different colours a decoded picture has (up to a limit). */
function colours(png, limit = 50) {
  const seen = new Set();
  const step = png.channels * 97;
  for (let i = 0; i < png.data.length && seen.size < limit; i += step) seen.add(png.data.readUIntBE(i, 3));
  return seen.size;
}

test('png() is the CLI\'s picture of the same state, at the asked size and scale', async () => {
  const page = await browser.newPage('lesson=euler&model=euler&euler=30,90,0&theme=dark');
  for (const [options, args] of [
    [{ width: 640, height: 360 }, ['--size', '640x360']],
    [{ width: 800, height: 600, scale: 2 }, ['--size', '800x600', '--scale', '2']],
  ]) {
    const { png, canonical } = await pagePng(page, options);
    const picture = decodePng(png);
    assert.equal(picture.width, options.width);
    assert.equal(picture.height, options.height);
    assert.ok(colours(picture) > 10, 'a picture, not one colour');
    assert.ok(cliPng(canonical, args).equals(png), `byte-identical to hypercam render '${canonical}' ${args.join(' ')}`);
  }
  // The default is 1080p; a state of another lesson gives another picture.
  const full = await pagePng(page, undefined);
  assert.deepEqual([decodePng(full.png).width, decodePng(full.png).height], [1920, 1080]);
  await page.evaluate(() => window.hypercam.set('lesson=slerp'));
  const other = await pagePng(page, { width: 640, height: 360 });
  assert.ok(cliPng(other.canonical, ['--size', '640x360']).equals(other.png));
  assert.ok(!cliPng('lesson=euler&model=euler&euler=30,90,0&theme=dark', ['--size', '640x360']).equals(other.png), 'the state is used');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('png() refuses bad arguments by name, and a 4K picture is made', async () => {
  const page = await browser.newPage('');
  const error = (o) => page.evaluate((o) => window.hypercam.png(o).then(() => 'resolved', (e) => String(e.message)), o);
  assert.match(await error({ width: 10, height: 100 }), /width 10 is not a whole number of pixels from 16 to 4096/);
  assert.match(await error({ width: 100, height: 5000 }), /height 5000 /);
  assert.match(await error({ width: 100.5 }), /width 100.5 is not a whole number/);
  assert.match(await error({ width: 100, height: 100, scale: 0 }), /scale 0 is not a number from 0.25 to 16/);
  assert.match(await error({ size: 3 }), /unknown option "size"/);
  const made = await page.evaluate(async () => {
    const t0 = performance.now();
    const png = await window.hypercam.png({ width: 3840, height: 2160 });
    const ms = performance.now() - t0;
    const view = new DataView(png.buffer, png.byteOffset);
    return { ms, bytes: png.length, width: view.getUint32(16), height: view.getUint32(20) };
  });
  assert.deepEqual([made.width, made.height], [3840, 2160], 'the PNG header says 3840x2160');
  console.log(`# a 3840x2160 picture in the page: ${made.ms.toFixed(0)} ms, ${(made.bytes / 1024).toFixed(0)} KiB`);
  await page.close();
});

test('S and the Save picture button download the PNG, named after the lesson', async () => {
  const page = await focusedPage(browser, 'lesson=doublecover&turn=120');
  const [byKey] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('s')]);
  assert.equal(byKey.suggestedFilename(), 'hypercam-doublecover.png');
  const saved = readFileSync(await byKey.path());
  const canonical = await page.evaluate(() => window.hypercam.canonical());
  assert.ok(cliPng(canonical, ['--size', '1920x1080']).equals(saved), 'the download is the CLI picture at 1920x1080');

  await page.evaluate(() => window.hypercam.set('model=euler&euler=10,20,30'));
  await settle(page);
  const b = (await layout(page)).buttons['save-picture'];
  assert.ok(b, 'the panel has a Save picture button');
  const [byButton] = await Promise.all([page.waitForEvent('download'), page.mouse.click(b.x + b.w / 2, b.y + b.h / 2)]);
  assert.equal(byButton.suggestedFilename(), 'hypercam.png', 'no lesson: the app\'s name');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('Ctrl+P reaches the browser\'s print, with a handout of the picture, state, text and numbers', async () => {
  const page = await focusedPage(browser, 'lesson=euler&model=euler&euler=30,90,0');
  // Headless Chromium has no print dialog: count the calls instead, and whether the picture
  // was ready at the moment print was called.
  await page.evaluate(() => {
    const img = /** @type {HTMLImageElement} */ (document.getElementById('handout-picture'));
    window['printed'] = [];
    window.print = () => window['printed'].push({ complete: img.complete, width: img.naturalWidth });
  });
  await page.keyboard.press('Control+p');
  await page.waitForFunction(() => window['printed'].length > 0, null, { timeout: 20_000 });
  const printed = await page.evaluate(() => window['printed']);
  assert.deepEqual(printed, [{ complete: true, width: 1920 }], 'print() once, with the picture decoded');

  await page.emulateMedia({ media: 'print' });
  const handout = await page.evaluate(() => {
    const shown = (id) => {
      const el = document.getElementById(id);
      const r = el.getBoundingClientRect();
      return getComputedStyle(el).display !== 'none' && r.width > 0 && r.height > 0;
    };
    return {
      canvas: shown('hypercam-canvas'),
      picture: shown('handout-picture'),
      title: document.getElementById('handout-title').textContent,
      state: document.getElementById('handout-state').textContent,
      text: document.getElementById('handout-text').textContent,
      numbers: [...document.querySelectorAll('#handout-numbers tr')].map((tr) => [tr.children[0].textContent, tr.children[1].textContent]),
      api: window.hypercam.numbers(),
      canonical: window.hypercam.canonical(),
    };
  });
  assert.equal(handout.canvas, false, 'the canvas (blank on paper) is not printed');
  assert.equal(handout.picture, true, 'the picture is');
  assert.equal(handout.title, 'Hypercam: Euler angles and gimbal lock');
  assert.equal(handout.state, handout.canonical);
  assert.ok(handout.text.length > 100, 'the lesson\'s text');
  assert.deepEqual(handout.numbers, handout.api, 'the numbers panel, row by row');
  // The printed page shows the picture: the screenshot of the print layout has its colours.
  const shot = decodePng(await page.screenshot());
  assert.ok(colours(shot) > 10, 'the print layout is not blank');
  const pdf = await page.pdf({ format: 'A4' });
  assert.ok(pdf.length > 50_000, `a PDF with the picture in it (${pdf.length} bytes)`);
  await page.emulateMedia({ media: 'screen' });

  // The browser's own Print (its menu, not Ctrl+P) gets a handout of the state of that moment.
  await page.evaluate(() => window.hypercam.set('lesson=slerp'));
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  const menu = await page.evaluate(() => [document.getElementById('handout-state').textContent, window.hypercam.canonical(), document.getElementById('handout-title').textContent]);
  assert.equal(menu[0], menu[1]);
  assert.equal(menu[2], 'Hypercam: Interpolation');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('Ctrl+S is not swallowed by the app: it is the browser\'s', async () => {
  const page = await focusedPage(browser, '');
  await page.keyboard.press('Control+s');
  await page.keyboard.press('Control+o');
  await page.waitForFunction(() => window['keys'].some(([k]) => k === 'o'));
  const keys = await page.evaluate(() => window['keys']);
  assert.deepEqual(keys.find(([k]) => k === 's'), ['s', false], 'Ctrl+S: the default (save the page) is left to the browser');
  assert.deepEqual(keys.find(([k]) => k === 'o'), ['o', true], 'Ctrl+O: still eframe\'s (the test sees a prevented default)');
  await page.close();
});
