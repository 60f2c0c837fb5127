// @ts-check
// `window.hypercam`, the page's API for scripts and tests (README, "The site"; types in
// types/hypercam.d.ts):
//
//   ready               Promise, resolves after the first frame has been drawn
//   state()             the report (same JSON as `hypercam inspect`) of the state last drawn
//   set(s)              Promise, resolves with the report after the next frame has drawn state
//                       string s; rejects with the parse error (and leaves the state as it is),
//                       and while the view is paused (no WebGL context; nothing is queued)
//   layout()            views, arcball and q's point, in CSS px of the page (null until known)
//   notice()            the notice shown to the user ("" when none)
//   numbers()           the numbers panel's rows of the last frame, [[label, text], ...]
//   frames()            frames drawn so far (counting on across a restart of the renderer)
//   canonical()         the canonical state string of the last frame
//   paused()            why the view is paused: null, 'lost' (the browser took the WebGL
//                       context) or 'offscreen' (an embed gave it back while out of view)
//   firstFrameMs        ms from navigation start to the first frame (null before)
//   wasmBytes()         the size of the wasm instance's memory (one per page), bytes
//   testPanic()         makes the app panic at its next frame (tests the panic display)
//   png({width, height, scale})  Promise of the PNG (Uint8Array) of the state last drawn,
//                       1920 x 1080 by default: the bytes `hypercam render` writes
import { errorText } from './host.js';
import { pictureOptions } from './picture.js';

const parseJson = (text) => (text ? JSON.parse(text) : null);

/**
 * The app's layout is relative to the canvas; the page's API gives page coordinates.
 * @param {any} layout
 * @param {HTMLCanvasElement} canvas
 */
function toPage(layout, canvas) {
  if (!layout) return layout;
  const { left, top } = canvas.getBoundingClientRect();
  const dx = left + window.scrollX;
  const dy = top + window.scrollY;
  if (dx === 0 && dy === 0) return layout;
  const pt = (p) => (Array.isArray(p) ? [p[0] + dx, p[1] + dy] : p);
  for (const v of [...Object.values(layout.views || {}), ...Object.values(layout.buttons || {})]) {
    v.x += dx;
    v.y += dy;
  }
  if (layout.arcball) layout.arcball.center = pt(layout.arcball.center);
  layout.q_point = pt(layout.q_point);
  return layout;
}

/**
 * The API over the host.
 * @param {import('./host.js').Host} host
 * @param {import('./notice.js').Notice} notice
 * @returns {HypercamApi}
 */
export function api(host, notice) {
  return {
    ready: host.ready,
    get firstFrameMs() {
      return host.firstFrameMs;
    },
    frames: () => host.frames(),
    state: () => parseJson(host.need().state()),
    canonical: () => host.need().canonical(),
    layout: () => toPage(parseJson(host.need().layout()), host.canvas),
    numbers: () => parseJson(host.need().numbers()),
    paused: () => host.paused,
    wasmBytes: () => (host.memory ? host.memory.buffer.byteLength : 0),
    testPanic: () => host.need().test_panic(),
    png(options) {
      const h = host.need();
      let args;
      try {
        args = pictureOptions(options);
      } catch (e) {
        return Promise.reject(e);
      }
      // After the current task: a 4K picture takes a moment, and the caller's code runs first.
      return new Promise((resolve, reject) => setTimeout(() => {
        try {
          resolve(h.png(args.width, args.height, args.scale));
        } catch (e) {
          reject(new Error(`png(): ${errorText(e)}`));
        }
      }, 0));
    },
    notice: () => notice.text(),
    set: (s) => host.set(s),
  };
}
