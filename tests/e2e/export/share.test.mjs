// @ts-check
// Share: L (or the panel's Share button) shows the link to the state as a QR code that a
// phone at the back of a hall can read (decoded here by jsQR, which knows nothing of the
// encoder), with modules of at least 8 px at a projector's 1280 x 720; Copy link and Copy
// embed code put the link and an iframe snippet with panel=none on the clipboard, and both
// open the same state; Esc closes the overlay and gives the keyboard back.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import jsqrModule from 'jsqr';
import { decodePng, focusedPage, launch, layout, ready, settle } from '../support/helpers.mjs';

/** @type {any} */
const jsqr = /** @type {any} */ (jsqrModule).default || jsqrModule;

let browser;
before(async () => {
  browser = await launch();
  await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: browser.origin });
});
after(async () => {
  await browser?.close();
});

const STATE = 'lesson=euler&model=euler&euler=30,90,0&panel=open';

/** Reads the QR code on the screen as a phone would: from a screenshot of the overlay. */
async function readCode(page) {
  const png = decodePng(await page.screenshot());
  const rgba = new Uint8ClampedArray(png.width * png.height * 4);
  for (let i = 0, j = 0; i < rgba.length; i += 4, j += png.channels) {
    rgba[i] = png.data[j];
    rgba[i + 1] = png.data[j + 1];
    rgba[i + 2] = png.data[j + 2];
    rgba[i + 3] = 255;
  }
  const found = jsqr(rgba, png.width, png.height);
  return found ? found.data : null;
}

test('L shows a QR code of the link to the state, readable from the back row at 1280x720', async () => {
  const page = await focusedPage(browser, STATE);
  assert.equal(await page.evaluate(() => document.getElementById('share').hidden), true);
  assert.equal(await readCode(page), null, 'no code before');
  await page.keyboard.press('l');
  await page.waitForFunction(() => !document.getElementById('share').hidden);
  const shown = await page.evaluate(() => ({
    link: /** @type {HTMLInputElement} */ (document.getElementById('share-link')).value,
    embed: /** @type {HTMLTextAreaElement} */ (document.getElementById('share-embed')).value,
    modulePx: Number(document.getElementById('share-qr').dataset.modulePx),
    modules: Number(document.getElementById('share-qr').dataset.modules),
    canonical: window.hypercam.canonical(),
    focus: document.activeElement && document.activeElement.id,
  }));
  const expected = `${browser.origin}/#${encodeURI(shown.canonical.replace(/&?panel=[a-z]+/, ''))}`;
  assert.equal(shown.link, expected, 'the link: this page with the state, without its panel=');
  assert.ok(shown.modulePx >= 8, `modules of ${shown.modulePx} px (at least 8 for the back row)`);
  assert.ok(shown.modules >= 21);
  assert.equal(await readCode(page), shown.link, 'the code decodes to the link');
  assert.equal(shown.focus, 'share-close', 'the keyboard is on the overlay');
  assert.match(shown.embed, /^<iframe src="[^"]+panel=none" width="960" height="540" [^>]*><\/iframe>$/);

  // Copy link, Copy embed code: the clipboard has them.
  await page.click('#share-copy-link');
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), shown.link);
  assert.equal(await page.evaluate(() => document.getElementById('share-status').textContent), 'Copied.');
  await page.click('#share-copy-embed');
  const embed = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(embed, shown.embed);

  // Esc closes it; keys go to the app again (R puts the camera back).
  await page.keyboard.press('Escape');
  assert.equal(await page.evaluate(() => document.getElementById('share').hidden), true);
  assert.equal(await readCode(page), null);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'hypercam-canvas', 'the keyboard is the app\'s again');
  await page.keyboard.press('Shift+ArrowLeft');
  await page.waitForFunction((c) => window.hypercam.canonical() !== c, shown.canonical);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();

  // The link opens the same state; the embed code's address opens it without the panel.
  const opened = await browser.context.newPage();
  await opened.goto(shown.link);
  await ready(opened);
  assert.equal(await opened.evaluate(() => window.hypercam.canonical()), shown.canonical.replace(/&?panel=[a-z]+/, ''));
  const src = /src="([^"]+)"/.exec(embed)[1].replaceAll('&amp;', '&');
  await opened.goto('about:blank');
  await opened.goto(src);
  await ready(opened);
  const l = await opened.evaluate(() => window.hypercam.layout());
  assert.equal(l.panel, 'none');
  await opened.close();
});

test('the panel\'s Share button opens it too, and a click beside the card closes it', async () => {
  const page = await browser.newPage('lesson=slerp');
  await settle(page);
  const b = (await layout(page)).buttons.share;
  assert.ok(b, 'the panel has a Share button');
  await page.mouse.click(b.x + b.w / 2, b.y + b.h / 2);
  await page.waitForFunction(() => !document.getElementById('share').hidden);
  const link = await page.evaluate(() => /** @type {HTMLInputElement} */ (document.getElementById('share-link')).value);
  assert.equal(await readCode(page), link);
  await page.mouse.click(5, 5); // the backdrop
  assert.equal(await page.evaluate(() => document.getElementById('share').hidden), true);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
