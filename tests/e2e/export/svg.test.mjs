// @ts-check
// `hypercam render -o out.svg` draws the picture `-o out.png` draws: for several states the
// release CLI writes both at 960x540, Chromium opens the SVG at exactly that viewport
// (deviceScaleFactor 1) and its screenshot is compared with the PNG. Needs only the CLI
// (built here when missing), not the wasm: `node --test tests/e2e/export/svg.test.mjs`.
//
// The two pictures cannot be equal: tiny-skia and Skia anti-alias edges differently, and the
// letters are rasterized by ab_glyph in one and by Skia's FreeType-hinted scaler in the other
// (the halo too: a dilation in one, a stroke in the other). Those differences are faint and
// sit on edges, where a pixel is part covered. So the tolerance is
// - at most MAX_FAR_SHARE of the pixels may differ by more than FAR (of 255) in some channel:
//   an edge pixel covered 30% in one and 60% in the other differs by less than that on the
//   demo's contrasts, a shape drawn elsewhere or in another colour by far more;
// - the mean absolute difference over all channels stays below MAX_MEAN.
// Measured with Debian's Chromium: these states' SVGs differ by more than FAR on 0.19% to 0.35%
// of the pixels, with a mean of 0.47 to 0.98 (text and the halos' edges, mostly: scale=2, with
// the largest letters, has the largest mean). The bounds leave room for another Chromium's
// anti-aliasing, yet the same state with the camera turned by 2 degrees (0.94%, 1.63) and
// another state (3.4%, 4.9) are refused: a test checks that.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_FLAGS, CLI, ROOT, decodePng } from '../support/helpers.mjs';

const [W, H] = [960, 540];
const FAR = 64;
const MAX_FAR_SHARE = 0.006;
const MAX_MEAN = 1.4;

/** A default state, lesson openings and key states, one view alone, scale=2, and the three themes. */
const STATES = {
  default: '',
  'euler-lock': 'lesson=euler&model=euler&euler=30,-90,0',
  'euler-lock-scale-2': 'lesson=euler&model=euler&euler=30,-90,0&scale=2',
  'hypersphere-only': 'q=-0.3,0.5,0.7,0.4&views=hypersphere',
  'slerp-light': 'lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7',
  'slerp-dark': 'lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=dark',
  'doublecover-contrast': 'lesson=doublecover&q=0.5,0.5,0.5,0.5&theme=contrast',
  'arcball-contrast': 'lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4&theme=contrast',
  'matrices-dark': 'lesson=matrices&theme=dark',
};

let dir = '';
let browser;
let page;
/** Set when a comparison fails: the pictures are then kept for a look. */
let keep = false;

before(async () => {
  if (!existsSync(CLI)) {
    execFileSync('cargo', ['build', '--release', '--locked', '-p', 'hypercam-core', '--bin', 'hypercam'], { cwd: ROOT, stdio: 'inherit' });
  }
  dir = mkdtempSync(join(tmpdir(), 'hypercam-svg-'));
  browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_FLAGS });
  const context = await browser.newContext({ viewport: { width: W, height: H }, deviceScaleFactor: 1 });
  page = await context.newPage();
});

after(async () => {
  await browser?.close();
  // Kept when a comparison failed, for its pictures (the failure names the folder).
  if (dir && !keep) rmSync(dir, { recursive: true, force: true });
});

/** `hypercam render STATE -o NAME.EXT --size 960x540`; the file's path. */
function render(state, name, ext) {
  const out = join(dir, `${name}.${ext}`);
  execFileSync(CLI, ['render', state, '-o', out, '--size', `${W}x${H}`]);
  return out;
}

/**
 * The SVG at `path` as Chromium draws it, once its embedded font is loaded (Chromium loads it
 * only for a text that uses it: `withText` false for an SVG without any).
 */
async function screenshot(path, withText = true) {
  await page.goto(pathToFileURL(path).href);
  const fonts = await page.evaluate(async () => {
    await document.fonts.ready;
    return [...document.fonts].map((f) => `${f.family} ${f.status}`);
  });
  assert.deepEqual(fonts, [`HypercamSans ${withText ? 'loaded' : 'unloaded'}`], 'the embedded font is used');
  return page.screenshot({ type: 'png' });
}

/** How far two decoded pictures of W x H are apart: the share of pixels off by more than FAR, the mean difference. */
function compare(a, b) {
  assert.equal(a.width, W);
  assert.equal(b.width, W);
  assert.equal(a.height, H);
  assert.equal(b.height, H);
  let far = 0;
  let sum = 0;
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const [p, q] = [a.at(x, y), b.at(x, y)];
      const d = [0, 1, 2].map((i) => Math.abs(p[i] - q[i]));
      if (Math.max(...d) > FAR) far++;
      sum += d[0] + d[1] + d[2];
    }
  }
  return { farShare: far / (W * H), mean: sum / (3 * W * H) };
}

const within = (d) => d.farShare <= MAX_FAR_SHARE && d.mean <= MAX_MEAN;
const show = (d) => `${(100 * d.farShare).toFixed(3)}% of pixels off by > ${FAR}, mean ${d.mean.toFixed(3)}`;

for (const [name, state] of Object.entries(STATES)) {
  test(`the SVG of '${state}' (${name}) looks like its PNG in Chromium`, async () => {
    const png = decodePng(readFileSync(render(state, name, 'png')));
    const svgPath = render(state, name, 'svg');
    const shot = await screenshot(svgPath);
    writeFileSync(join(dir, `${name}.chromium.png`), shot);
    const d = compare(png, decodePng(shot));
    console.log(`${name}: ${readFileSync(svgPath).length} bytes of SVG; ${show(d)}`);
    keep ||= !within(d);
    assert.ok(within(d), `${name}: ${show(d)} (limits ${100 * MAX_FAR_SHARE}%, ${MAX_MEAN}); pictures in ${dir}`);
  });
}

test('the comparison fails for a wrong picture', async () => {
  // Another state's SVG, the same state with the camera turned by 2 degrees or in another
  // theme: each must be told apart from the PNG, or the tolerance would let anything through.
  const png = decodePng(readFileSync(render(STATES['euler-lock'], 'wrong-png', 'png')));
  for (const [name, state] of [
    ['other-state', STATES.default],
    ['turned-2deg', 'lesson=euler&model=euler&euler=32,-90,0'],
    ['other-theme', `${STATES['euler-lock']}&theme=dark`],
  ]) {
    const d = compare(png, decodePng(await screenshot(render(state, name, 'svg'))));
    console.log(`wrong picture ${name}: ${show(d)}`);
    assert.ok(!within(d), `${name} passed as the euler-lock picture: ${show(d)}`);
  }
  // The right picture without its labels and captions: the text must count too.
  const svg = readFileSync(render(STATES['euler-lock'], 'no-text', 'svg'), 'utf8');
  const textless = join(dir, 'no-text-stripped.svg');
  writeFileSync(textless, svg.replace(/<text[^]*?<\/text>\n/g, ''));
  const d = compare(png, decodePng(await screenshot(textless, false)));
  console.log(`wrong picture no-text: ${show(d)}`);
  assert.ok(!within(d), `the picture without its text passed: ${show(d)}`);
});
