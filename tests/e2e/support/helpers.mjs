// @ts-check
// Shared by the browser tests and scripts/measure.mjs: the static server on a free loopback
// port, Debian's Chromium through playwright-core, page helpers, and a small PNG decoder for
// screenshots.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { inflateSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import { serve } from '../../../scripts/serve.mjs';
import { CLI, DIST, ROOT } from '../../paths.mjs';

export { CLI, DIST, ROOT };
/** `hypercam ARGS...` printing JSON (inspect, lessons), parsed. */
export const cliJson = (...args) => JSON.parse(execFileSync(CLI, args, { encoding: 'utf8' }));

/** The bytes `hypercam render STATE -o FILE.png ARGS...` writes (the page's png() must be them). */
export function cliPng(state, args = []) {
  const dir = mkdtempSync(join(tmpdir(), 'hypercam-render-'));
  try {
    const out = join(dir, 'out.png');
    execFileSync(CLI, ['render', state, '-o', out, ...args]);
    return readFileSync(out);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
/** The lesson registry as `hypercam lessons` prints it: the tests walk it. */
export const lessonRegistry = () => cliJson('lessons');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

/** The flags that make headless Debian Chromium quiet, offline and WebGL2-capable (SwiftShader). */
export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--enable-unsafe-swiftshader',
];
/** Added to test the page without WebGL (eframe then gets no context). */
export const NO_WEBGL_FLAGS = ['--disable-gpu', '--disable-software-rasterizer'];

export const VIEWPORT = { width: 1280, height: 720 };

/**
 * Starts the server on dist/ and Chromium with a fresh profile (`hasTouch` for touch-event
 * tests). Returns
 * `{ origin, context, newPage, close }`; `newPage(hash)` opens the site with that hash and
 * records console errors, page errors and every request URL on the page object.
 */
export async function launch({ flags = [], hasTouch = false } = {}) {
  const server = await serve({ root: DIST, port: 0 });
  const origin = server.url.replace(/\/$/, '');
  let context, userDataDir;
  try {
    ({ context, userDataDir } = await startChromium(flags, VIEWPORT, { hasTouch }));
  } catch (e) {
    await server.close();
    throw e;
  }
  const newPage = async (hash = '', { waitReady = true } = {}) => {
    const page = watch(await context.newPage());
    await page.goto(`${origin}/${hash ? '#' + hash : ''}`);
    if (waitReady) await ready(page);
    return page;
  };
  const close = async () => {
    await context.close().catch(() => {});
    await server.close();
    rmSync(userDataDir, { recursive: true, force: true });
  };
  return { origin, context, newPage, close };
}

/**
 * Chromium with a fresh profile (the project's flags, then `flags`): `{ context, userDataDir }`
 * (launch, launchTwoSites, the offline tests); the caller removes `userDataDir` when done.
 */
export async function startChromium(flags = [], viewport = VIEWPORT, { hasTouch = false } = {}) {
  const userDataDir = mkdtempSync(join(tmpdir(), 'hypercam-chromium-'));
  try {
    const context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: CHROMIUM,
      headless: true,
      args: [...CHROMIUM_FLAGS, ...flags],
      viewport,
      deviceScaleFactor: 1,
      hasTouch,
    });
    return { context, userDataDir };
  } catch (e) {
    rmSync(userDataDir, { recursive: true, force: true });
    throw e;
  }
}

/**
 * The deck and the app on two sites, as a lecture embedding Hypercam from elsewhere has them:
 * dist/ served twice, the deck's side as `http://localhost:P1` and the app's as
 * `http://127.0.0.1:P2` (a cross-site iframe, in its own renderer process). `delayWasmMs`
 * holds the app's wasm back (an app that arrives late). Returns `{ deckOrigin, appOrigin,
 * context, newPage(path), close }`; `newPage(path)` opens `deckOrigin + path` (`{app}` in the
 * path becomes the app's URL) and records console errors (also the iframes') and requests.
 */
export async function launchTwoSites({ flags = [], delayWasmMs = 0, viewport = VIEWPORT } = {}) {
  const deckServer = await serve({ root: DIST, port: 0 });
  const appServer = await serve({ root: DIST, port: 0, delayWasmMs });
  const deckOrigin = `http://localhost:${deckServer.port}`;
  const appOrigin = `http://127.0.0.1:${appServer.port}`;
  let context, userDataDir;
  try {
    ({ context, userDataDir } = await startChromium(flags, viewport));
  } catch (e) {
    await deckServer.close();
    await appServer.close();
    throw e;
  }
  const newPage = async (path) => {
    // Console messages of cross-site iframes come through the page's event too.
    const page = watch(await context.newPage());
    await page.goto(deckOrigin + path.replaceAll('{app}', encodeURIComponent(appOrigin + '/')));
    return page;
  };
  const close = async () => {
    await context.close().catch(() => {});
    await deckServer.close();
    await appServer.close();
    rmSync(userDataDir, { recursive: true, force: true });
  };
  return { deckOrigin, appOrigin, context, newPage, close };
}

/** Records the page's console errors, page errors and every request URL on the page object. */
export function watch(page) {
  page.consoleErrors = [];
  page.requests = [];
  page.on('console', (m) => m.type() === 'error' && page.consoleErrors.push(m.text()));
  page.on('pageerror', (e) => page.consoleErrors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => page.requests.push(r.url()));
  return page;
}

/** The page's `window.hypercam.state()`: the report of the state drawn. */
export const state = (page) => page.evaluate(() => window.hypercam.state());
/** The page's `window.hypercam.layout()`: where the views are, CSS px. */
export const layout = (page) => page.evaluate(() => window.hypercam.layout());
/** Queues a state string, as a changed URL hash would. */
export const set = (page, s) => page.evaluate((s) => window.hypercam.set(s), s);

/** Waits for `window.hypercam.ready` (the first frame). */
export async function ready(page, timeout = 60_000) {
  await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout, polling: 50 });
  await page.evaluate(() => window.hypercam.ready);
}

/**
 * A page of `browser` (from launch()) at `hash` with the keyboard on the app: a click in the
 * world view gives the canvas the focus (and turns nothing: no movement).
 */
export async function focusedPage(browser, hash) {
  const page = await browser.newPage(hash);
  await settle(page);
  const w = (await layout(page)).views.world;
  await page.mouse.click(w.x + w.w / 2, w.y + 30);
  await settle(page);
  return page;
}

/**
 * Waits until a page's frame counter stays put for `quietFrames` animation frames in a row:
 * `counter` is 'frames' (the app's `hypercam.frames()`) or 'gl' (the WebGL frames counted by
 * gl-frames.mjs). Used by `settle` and gl-frames' `untilQuiet`.
 */
export async function waitStill(page, counter, quietFrames, timeout) {
  await page.evaluate(({ counter, quietFrames, timeout }) => /** @type {Promise<void>} */ (new Promise((resolve, reject) => {
    const read = counter === 'gl' ? () => /** @type {any} */ (window).__gl.frames : () => window.hypercam.frames();
    const t0 = performance.now();
    let last = -1;
    let still = 0;
    const tick = () => {
      const f = read();
      still = f === last ? still + 1 : 0;
      last = f;
      if (still >= quietFrames) return resolve();
      if (performance.now() - t0 > timeout) return reject(new Error(`the page kept drawing for ${timeout} ms`));
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  })), { counter, quietFrames, timeout });
}

/** Waits until the app has drawn everything queued: the frame count stays put for 3 animation frames. */
export const settle = (page, timeout = 10_000) => waitStill(page, 'frames', 3, timeout);

/** The median of `xs`. */
export function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/** Decodes an 8-bit RGB or RGBA, non-interlaced PNG (what Chromium's screenshots are). */
export function decodePng(buf) {
  if (buf.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let off = 8;
  let width, height, colorType, bitDepth, interlace;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off);
    const type = buf.toString('latin1', off + 4, off + 8);
    const data = buf.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      bitDepth = data[8];
      colorType = data[9];
      interlace = data[12];
    } else if (type === 'IDAT') idat.push(data);
    else if (type === 'IEND') break;
    off += 12 + len;
  }
  const channels = { 2: 3, 6: 4 }[colorType];
  if (bitDepth !== 8 || !channels || interlace) throw new Error(`unsupported PNG (depth ${bitDepth}, colour type ${colorType})`);
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const px = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = px.subarray(y * stride, (y + 1) * stride);
    const prev = y > 0 ? px.subarray((y - 1) * stride, y * stride) : Buffer.alloc(stride);
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? row[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let v = src[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      row[i] = v & 255;
    }
  }
  return {
    width,
    height,
    /** The pixels, row by row, `channels` bytes each (3: RGB, 4: RGBA). */
    data: px,
    channels,
    /** [r, g, b] at integer pixel (x, y). */
    at(x, y) {
      const i = y * stride + x * channels;
      return [px[i], px[i + 1], px[i + 2]];
    },
  };
}

/** The colour of the page's pixel at CSS px (x, y) (deviceScaleFactor 1). */
export async function pixelAt(page, x, y) {
  const png = decodePng(await page.screenshot({ type: 'png' }));
  return png.at(Math.floor(x), Math.floor(y));
}

// --- Quaternions [w, x, y, z] (Hamilton products, the lecture's) ---------------------------

export const qmul = ([aw, ax, ay, az], [bw, bx, by, bz]) => [
  aw * bw - ax * bx - ay * by - az * bz,
  aw * bx + ax * bw + ay * bz - az * by,
  aw * by - ax * bz + ay * bw + az * bx,
  aw * bz + ax * by - ay * bx + az * bw,
];
export const qconj = ([w, x, y, z]) => [w, -x, -y, -z];
export const qdot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
/** The angle in degrees of the rotation from q to p (q and -q are the same rotation). */
export const rotationAngleDeg = (q, p) => (2 * Math.acos(Math.min(1, Math.abs(qdot(q, p)))) * 180) / Math.PI;
/** The unit axis of the rotation of quaternion r (world frame), or null for the identity. */
export function rotationAxis(r) {
  const n = Math.hypot(r[1], r[2], r[3]);
  return n < 1e-12 ? null : [r[1] / n, r[2] / n, r[3] / n];
}
