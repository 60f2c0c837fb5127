// @ts-check
// `window.hypercam`, the page's API for scripts and tests: README's table, typed in
// types/hypercam.d.ts.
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
 * @param {import('./picture.js').PictureModule} pictures
 * @param {import('./exercise.js').Exercises} exercises
 * @returns {HypercamApi}
 */
export function api(host, notice, pictures, exercises) {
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
      // The state drawn now; rendered after the current task (a 4K picture takes a moment, and
      // the caller's code runs first), by the picture module (fetched on its first use).
      const canonical = h.canonical();
      const exercise = h.exercise();
      return new Promise((resolve) => setTimeout(resolve, 0))
        .then(() => pictures.png(canonical, exercise, args))
        .catch((e) => {
          throw new Error(`png(): ${errorText(e)}`);
        });
    },
    notice: () => notice.text(),
    set: (s) => host.set(s),
    answer: (text) => exercises.answer(text),
  };
}
