// @ts-check
// Crisp when scaled (decision 52): reveal.js scales a slide with a CSS transform, which the
// canvas's ResizeObserver ignores, so eframe would draw at the untransformed size and blur it
// up. Told the slide's scale s (messages.js), the page lays the canvas out s times larger,
// scales it back by the same transform and reports devicePixelRatio × s to eframe: egui's
// points stay the iframe's CSS px, the backing store has the pixels shown.
import { Bindings } from './events.js';

export class Scale {
  #bindings = new Bindings();
  /** The scale in use. */
  #scale = 1;
  /** The slide's scale the deck asked for (1 when not on a scaled slide). */
  #requested = 1;
  /** The GPU's largest texture side (setMaxSide): a larger canvas cannot be presented. */
  #maxSide = 8192;
  #descriptor = Object.getOwnPropertyDescriptor(window, 'devicePixelRatio')
    || Object.getOwnPropertyDescriptor(Window.prototype, 'devicePixelRatio');

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
  }

  /** The browser's own devicePixelRatio. */
  nativePixelRatio() {
    const d = this.#descriptor;
    const r = d && d.get ? d.get.call(window) : 1;
    return r > 0 && Number.isFinite(r) ? r : 1;
  }

  /** What eframe is told: the browser's ratio times the scale. */
  pixelRatio() {
    return this.nativePixelRatio() * this.#scale;
  }

  bind() {
    const b = this.#bindings;
    const d = this.#descriptor;
    if (d && d.get && d.configurable) {
      const own = !!Object.getOwnPropertyDescriptor(window, 'devicePixelRatio');
      Object.defineProperty(window, 'devicePixelRatio', { configurable: true, enumerable: true, get: () => this.pixelRatio() });
      // Back to the browser's own: the window's descriptor, or the prototype's getter.
      b.add(() => (own ? Object.defineProperty(window, 'devicePixelRatio', d) : delete /** @type {any} */ (window).devicePixelRatio));
    }
    b.listen(window, 'resize', () => this.fit());
    b.add(this.host.on('starting', (_handle, canvas) => {
      this.#apply(canvas);
      this.fit();
    }));
  }

  unbind() {
    this.#bindings.release();
  }

  /**
   * The largest texture the GPU presents (read when WebGL2 was detected).
   * @param {number} side
   */
  setMaxSide(side) {
    if (side > 0) this.#maxSide = Math.min(side, 16384);
  }

  /**
   * The slide's scale, from the deck.
   * @param {number} s
   */
  request(s) {
    this.#requested = s;
    this.fit();
  }

  /**
   * The backing store's scale: the deck's, but not below 1 (a slide shown smaller than its
   * iframe, the overview, is drawn at the iframe's own size) and never beyond the largest
   * texture the GPU presents. A window wider than that (8193 px here) gets a scale below 1: the
   * picture is drawn at the largest size the GPU can present and stretched the last bit, where
   * eframe's surface would otherwise fail to configure and the app panic. Rounded down to a
   * hundredth, so the backing store never rounds up past the limit.
   */
  fit() {
    const side = Math.max(window.innerWidth, window.innerHeight, 1) * this.nativePixelRatio();
    const s = Math.floor(Math.min(Math.max(this.#requested, 1), this.#maxSide / side) * 100) / 100;
    if (s === this.#scale || !(s > 0)) return;
    this.#scale = s;
    this.#apply(this.host.canvas);
  }

  /** @param {HTMLCanvasElement} c */
  #apply(c) {
    const s = this.#scale;
    c.style.width = s === 1 ? '' : `${100 * s}%`;
    c.style.height = s === 1 ? '' : `${100 * s}%`;
    c.style.transform = s === 1 ? '' : `scale(${1 / s})`;
    c.style.transformOrigin = s === 1 ? '' : '0 0';
  }
}
