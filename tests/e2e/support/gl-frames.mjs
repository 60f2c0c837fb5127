// @ts-check
// Counting what a page draws, the same way for the app and for the bench's baseline app: a
// frame is a task that issued WebGL draw calls (eframe paints a frame in one
// requestAnimationFrame callback), whatever the app thinks it drew. Used by
// scripts/bench-web.mjs and by the browser test of one frame per pointer move.
import { waitStill } from './helpers.mjs';

/**
 * The init script (`context.addInitScript(countGlFrames)`): wraps WebGL2's methods so that
 * `window.__gl` holds `{ frames, draws, arrayDraws, uploadBytes, calls }`, counted from the
 * page's start (`calls`: every call of a method of the WebGL2 context, state and queries
 * included). Each wrapper adds a few tens of nanoseconds per call, to the app and the baseline
 * alike.
 */
export function countGlFrames() {
  // arrayDraws: the non-indexed draws, which are the app's own (its views' scenes and their
  // blits; egui draws indexed meshes).
  const counts = { frames: 0, draws: 0, arrayDraws: 0, uploadBytes: 0, calls: 0 };
  Object.defineProperty(window, '__gl', { value: counts });
  let inFrame = false;
  const drew = () => {
    counts.draws++;
    if (inFrame) return;
    inFrame = true;
    counts.frames++;
    // The frame's task ends before its microtasks run: the next draw is another frame's.
    queueMicrotask(() => { inFrame = false; });
  };
  const proto = WebGL2RenderingContext.prototype;
  // Every method, counted once per call (before the draws' and uploads' own wrappers below).
  for (const name of Object.getOwnPropertyNames(proto)) {
    const d = Object.getOwnPropertyDescriptor(proto, name);
    if (name === 'constructor' || !d || typeof d.value !== 'function') continue;
    const original = d.value;
    proto[name] = function (...args) {
      counts.calls++;
      return original.apply(this, args);
    };
  }
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    const original = proto[name];
    const arrays = name.startsWith('drawArrays');
    proto[name] = function (...args) {
      drew();
      if (arrays) counts.arrayDraws++;
      return original.apply(this, args);
    };
  }
  /** The bytes of an upload's source: `length` elements from `srcOffset`, or the whole view. */
  const bytesOf = (data, srcOffset, length) => {
    if (!data || typeof data.byteLength !== 'number') return 0;
    const size = data.BYTES_PER_ELEMENT || 1;
    if (length) return length * size;
    return data.byteLength - (srcOffset || 0) * size;
  };
  /** @type {Array<[string, number]>} The uploads, and the position of their data argument. */
  const uploads = [['bufferData', 1], ['bufferSubData', 2], ['texSubImage2D', 8], ['texImage2D', 8]];
  for (const [name, dataArg] of uploads) {
    const original = proto[name];
    proto[name] = function (...args) {
      const data = args[dataArg];
      if (data && typeof data === 'object') counts.uploadBytes += bytesOf(data, args[dataArg + 1], args[dataArg + 2]);
      return original.apply(this, args);
    };
  }
}

/** The page's counts so far: `{ frames, draws, arrayDraws, uploadBytes, calls }`. */
export const glCounts = (page) => page.evaluate(() => ({ .../** @type {any} */ (window).__gl }));

/**
 * Waits until the page draws nothing for `quietFrames` animation frames in a row (default 4,
 * about 67 ms at 60 Hz): everything a step asked for has been drawn, follow-ups included.
 */
export const untilQuiet = (page, { quietFrames = 4, timeout = 20_000 } = {}) => waitStill(page, 'gl', quietFrames, timeout);

/**
 * The `i`-th of `n` points of a drag around a circle of `radius` CSS px about `center`, the
 * first at its right: each step is a move of 2π·radius/n px, as a hand's drag gives.
 */
export function circlePoint(center, radius, i, n) {
  const a = (2 * Math.PI * i) / n;
  return { x: center.x + radius * Math.cos(a), y: center.y + radius * Math.sin(a) };
}

/**
 * A drag of `moves` pointer moves around a circle in `rect` (`{x, y, w, h}`, CSS px), the whole
 * circle or the fraction `arc` of it: presses,
 * then moves one step at a time and waits until the page is quiet after each, so every frame a
 * move causes is counted (not merged with the next move's). `snapshot()` (optional, async) is
 * read just before the first move and just after the last one has settled (the bench's CDP
 * metrics). Returns the GL counts of the moves alone (the press and release not included):
 * `{ frames, draws, uploadBytes, calls, moves, start, end }` (`start`, `end`: the snapshots).
 * @param {import('playwright-core').Page} page
 * @param {{ x: number, y: number, w: number, h: number }} rect
 * @param {number} moves
 * @param {{ radius?: number, arc?: number, snapshot?: () => Promise<any> }} [options]
 */
export async function dragInSteps(page, rect, moves, { radius, arc = 1, snapshot = async () => null } = {}) {
  const center = { x: rect.x + rect.w / 2, y: rect.y + rect.h / 2 };
  const r = radius ?? Math.min(rect.w, rect.h) / 4;
  const first = circlePoint(center, r, 0, moves / arc);
  await page.mouse.move(first.x, first.y);
  await untilQuiet(page);
  await page.mouse.down();
  await untilQuiet(page);
  const before = await glCounts(page);
  const start = await snapshot();
  for (let i = 1; i <= moves; i++) {
    const p = circlePoint(center, r, i, moves / arc);
    await page.mouse.move(p.x, p.y);
    await untilQuiet(page);
  }
  const end = await snapshot();
  const after = await glCounts(page);
  await page.mouse.up();
  await untilQuiet(page);
  return { frames: after.frames - before.frames, draws: after.draws - before.draws, uploadBytes: after.uploadBytes - before.uploadBytes, calls: after.calls - before.calls, moves, start, end };
}

/**
 * Pointer moves around a circle of `radius` CSS px about `center` for `ms` milliseconds (the
 * button already down), 60 to a turn, one every `pauseMs` (0: as fast as the browser takes
 * them). Returns how many moves were made.
 * @param {import('playwright-core').Page} page
 * @param {{ x: number, y: number }} center
 */
export async function circleFor(page, center, radius, ms, { pauseMs = 0 } = {}) {
  const end = Date.now() + ms;
  let moves = 0;
  while (Date.now() < end) {
    const p = circlePoint(center, radius, ++moves, 60);
    await page.mouse.move(p.x, p.y);
    if (pauseMs) await page.waitForTimeout(pauseMs);
  }
  return moves;
}
