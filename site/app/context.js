// @ts-check
// A lost WebGL context pauses the view, it does not break it (decision 51): the browser takes
// the oldest context away beyond about 16, and eframe has no way back, so the view is paused
// (host.pause) and a click, or the context restored, starts a new renderer on the last state
// (host.resume). An embed out of view gives its context back after ?offscreen-release=MS
// (30 s by default, 0 never) and resumes by itself when seen again.
import { Bindings } from './events.js';
import { errorText } from './host.js';

const $ = (id) => document.getElementById(id);

/** The delay before an embed out of view gives its context back, ms (0: never). */
function releaseDelay() {
  const query = new URLSearchParams(location.search);
  const v = Number(query.get('offscreen-release'));
  return query.has('offscreen-release') && v >= 0 ? v : 30_000;
}

export class Context {
  #bindings = new Bindings();
  #onScreen = true;
  /** @type {any} */
  #timer = null;
  #delay = releaseDelay();

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
  }

  bind() {
    const b = this.#bindings;
    const host = this.host;
    b.add(host.on('starting', (_handle, canvas) => this.#watch(canvas)));
    b.add(host.on('pause', (reason) => this.#paused(reason)));
    b.add(host.on('resuming', () => { $('paused-message').textContent = 'Resuming…'; }));
    b.add(host.on('resume', () => { $('paused').hidden = true; }));
    b.add(host.on('stop', () => { $('paused').hidden = true; }));
    b.listen($('paused'), 'click', () => this.resume());
    if (host.embedded && typeof IntersectionObserver === 'function') {
      // The root element, not the canvas: the canvas is replaced when the renderer restarts.
      const observer = new IntersectionObserver((entries) => this.#visible(entries[entries.length - 1].isIntersecting));
      observer.observe(document.documentElement);
      b.add(() => observer.disconnect());
    }
    b.add(() => clearTimeout(this.#timer));
  }

  unbind() {
    this.#bindings.release();
  }

  /** Starts a new renderer on the paused state; says so if it cannot. */
  async resume() {
    try {
      await this.host.resume();
    } catch (e) {
      $('paused-message').textContent = `The view could not resume (${errorText(e)}); click to try again`;
    }
  }

  /** @param {HTMLCanvasElement} c */
  #watch(c) {
    const host = this.host;
    c.addEventListener('webglcontextlost', (e) => {
      e.preventDefault(); // asks the browser for webglcontextrestored when it can
      if (c === host.canvas && !host.resuming) host.pause('lost');
    });
    c.addEventListener('webglcontextrestored', () => {
      if (c === host.canvas && host.paused === 'lost') this.resume();
    });
  }

  /** @param {'lost' | 'offscreen'} reason */
  #paused(reason) {
    if (reason === 'offscreen') {
      // Give the context back now rather than at garbage collection, so the slot is free.
      try {
        const gl = this.host.canvas.getContext('webgl2');
        const ext = gl && gl.getExtension('WEBGL_lose_context');
        if (ext && !gl.isContextLost()) ext.loseContext();
      } catch {
        // nothing to give back
      }
    }
    $('paused-message').textContent = reason === 'offscreen'
      ? 'Paused while off-screen; click to resume'
      : 'This view was paused by the browser; click to resume';
    $('paused').hidden = false;
  }

  /** @param {boolean} visible */
  #visible(visible) {
    const host = this.host;
    const was = this.#onScreen;
    this.#onScreen = visible;
    clearTimeout(this.#timer);
    this.#timer = null;
    if (visible) {
      if (!was && host.paused) this.resume();
      return;
    }
    if (this.#delay > 0) {
      this.#timer = setTimeout(() => {
        if (!this.#onScreen && host.live && host.firstFrameMs !== null) host.pause('offscreen');
      }, this.#delay);
    }
  }
}
