// @ts-check
// Counting what a page draws, the same way for the app and for the bench's baseline app: a
// frame is a task that issued WebGL draw calls (eframe paints a frame in one
// requestAnimationFrame callback), whatever the app thinks it drew. Used by
// scripts/bench-web.mjs and by the browser test of one frame per pointer move.
import { waitStill } from './helpers.mjs';

/**
 * The init script (`context.addInitScript(countGlFrames)`): wraps WebGL2's methods so that
 * `window.__gl` holds `{ frames, draws, arrayDraws, uploadBytes, calls, eguiUploadBytes,
 * appUploadBytes }`, counted from the page's start (`calls`: every call of a method of the
 * WebGL2 context, state and queries included). Each wrapper adds a few tens of nanoseconds per
 * call, to the app and the baseline alike.
 *
 * Whose upload: egui draws indexed meshes (`drawElements*`), the app's own views and their
 * blits draw arrays. Each buffer and texture is egui's or the app's by the draws that use it
 * (the buffers bound to vertex attributes, uniform blocks and the index target, the textures
 * bound, since the last draw), and the bytes uploaded into it are counted for that side
 * (`eguiUploadBytes`, `appUploadBytes`; bytes into an object no draw has used yet are in
 * neither).
 */
export function countGlFrames() {
  // arrayDraws: the non-indexed draws, which are the app's own (its views' scenes and their
  // blits; egui draws indexed meshes).
  const counts = { frames: 0, draws: 0, arrayDraws: 0, uploadBytes: 0, calls: 0 };
  /** Bytes uploaded into each buffer or texture, and whose it is (by the draws that used it). */
  const uploaded = new Map();
  const owner = new Map();
  const sideBytes = (side) => {
    let n = 0;
    for (const [object, bytes] of uploaded) if (owner.get(object) === side) n += bytes;
    return n;
  };
  Object.defineProperty(counts, 'eguiUploadBytes', { enumerable: true, get: () => sideBytes('egui') });
  Object.defineProperty(counts, 'appUploadBytes', { enumerable: true, get: () => sideBytes('app') });
  Object.defineProperty(window, '__gl', { value: counts });
  let inFrame = false;
  /** The objects bound since the last draw, and what is bound at each target now. */
  let used = new Set();
  const bound = new Map();
  const drew = (side) => {
    for (const object of used) owner.set(object, side);
    used = new Set();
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
  const wrap = (name, before) => {
    const original = proto[name];
    proto[name] = function (...args) {
      before(args);
      return original.apply(this, args);
    };
  };
  const ELEMENT_ARRAY_BUFFER = 0x8893;
  const ARRAY_BUFFER = 0x8892;
  wrap('bindBuffer', ([target, buffer]) => {
    bound.set(target, buffer);
    if (buffer && target === ELEMENT_ARRAY_BUFFER) used.add(buffer);
  });
  wrap('bindTexture', ([target, texture]) => {
    bound.set(target, texture);
    if (texture) used.add(texture);
  });
  wrap('bindBufferRange', ([, , buffer]) => buffer && used.add(buffer));
  wrap('bindBufferBase', ([, , buffer]) => buffer && used.add(buffer));
  for (const name of ['vertexAttribPointer', 'vertexAttribIPointer']) {
    wrap(name, () => {
      const buffer = bound.get(ARRAY_BUFFER);
      if (buffer) used.add(buffer);
    });
  }
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    const arrays = name.startsWith('drawArrays');
    wrap(name, () => {
      drew(arrays ? 'app' : 'egui');
      if (arrays) counts.arrayDraws++;
    });
  }
  /** The bytes of an upload's source: `length` elements from `srcOffset`, or the whole view. */
  const bytesOf = (data, srcOffset, length) => {
    if (!data || typeof data.byteLength !== 'number') return 0;
    const size = data.BYTES_PER_ELEMENT || 1;
    if (length) return length * size;
    return data.byteLength - (srcOffset || 0) * size;
  };
  /** @type {Array<[string, number, (args: any[]) => number]>} The uploads, the position of their data argument, their target. */
  const uploads = [['bufferData', 1, (a) => a[0]], ['bufferSubData', 2, (a) => a[0]], ['texSubImage2D', 8, (a) => a[0]], ['texImage2D', 8, (a) => a[0]]];
  for (const [name, dataArg, target] of uploads) {
    wrap(name, (args) => {
      const data = args[dataArg];
      if (!(data && typeof data === 'object')) return;
      const bytes = bytesOf(data, args[dataArg + 1], args[dataArg + 2]);
      counts.uploadBytes += bytes;
      const object = bound.get(target(args));
      if (object) uploaded.set(object, (uploaded.get(object) ?? 0) + bytes);
    });
  }
}

/** The page's counts so far: `{ frames, draws, arrayDraws, uploadBytes, calls, eguiUploadBytes, appUploadBytes }`. */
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
 * `{ frames, draws, uploadBytes, eguiUploadBytes, appUploadBytes, calls, moves, start, end }`
 * (`start`, `end`: the snapshots).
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
  const delta = (key) => after[key] - before[key];
  return {
    frames: delta('frames'),
    draws: delta('draws'),
    uploadBytes: delta('uploadBytes'),
    eguiUploadBytes: delta('eguiUploadBytes'),
    appUploadBytes: delta('appUploadBytes'),
    calls: delta('calls'),
    moves,
    start,
    end,
  };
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
