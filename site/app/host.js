// @ts-check
// The host: the one object the page's controllers share (reveal.js's `Reveal` for its
// controllers). It holds the wasm handle, the canvas it draws on and whether the view is
// paused, starts and restarts the renderer, queues states (set()), and tells the controllers
// what happened, from the app's own callbacks (a frame drawn, a change, a panic, an action):
//
//   starting (handle, canvas)  a renderer is about to start on `canvas` (the first, or a resume)
//   ready                      the first frame has been drawn (`ready` resolves)
//   change (canonical, byUser) the state changed (byUser: not by a set() still on its way)
//   frame                      a frame was drawn (after its change and its set() promises)
//   set                        a state was asked for
//   action (name)              the user asked the page for `save-picture`, `share` or `load-conventions`
//   pause (reason, state)      the renderer was stopped, keeping `state` ('lost', 'offscreen')
//   resuming                   a new renderer is starting after a pause
//   resume (reason)            it drew its first frame: the pause is over
//   panic (message)            the app panicked (then stop)
//   stop (error)               the app stopped for good (a panic, no WebGL2, a failed start)
//
// Controllers emit their own on it too: `release` (pointer.js ended a drag), `deck-key`
// ({key, code, keyCode}: keyboard.js hands a key to the deck), `published` (canonical:
// location.js wrote the state to the URL).
import { WebHandle } from '../pkg/hypercam_web.js';
import { Emitter } from './events.js';

/** The message of an error (or of anything thrown). */
export const errorText = (e) => String(e && e.message ? e.message : e);

/** Is the WebGL context of a canvas eframe drew on lost? */
export function contextLost(canvas) {
  try {
    const gl = canvas.getContext('webgl2');
    return !!gl && gl.isContextLost();
  } catch {
    return false;
  }
}

export class Host extends Emitter {
  /** @type {WebHandle | null} The running renderer's handle (the last one, once stopped). */
  handle = null;
  /** @type {null | 'lost' | 'offscreen'} Why the view is paused. */
  paused = null;
  /** The state the view shows when it resumes (the URL may change it meanwhile: location.js). */
  pausedState = '';
  /** A new renderer is starting after a pause, and has drawn nothing yet. */
  resuming = false;
  /** The app stopped for good. */
  stopped = false;
  /** @type {number | null} performance.now() at the first frame. */
  firstFrameMs = null;
  /** @type {string | null} The canonical state of the last change (or of the first frame). */
  canonical = null;
  /** set() calls not drawn yet. */
  pendingSets = 0;
  /** @type {string | null} The message of a panic, as soon as the app reports it. */
  panicMessage = null;
  /** @type {WebAssembly.Memory | null} The wasm instance's memory (wasmBytes()). */
  memory = null;
  /** @type {Promise<void>} */
  ready;

  #resolveReady = () => {};
  /** @type {(e: Error) => void} */
  #rejectReady = () => {};
  /** Frames drawn by the renderers before the current one (they restart after a pause). */
  #framesBefore = 0;
  /** @type {{ after: number, resolve: (report: any) => void, reject: (e: Error) => void }[]} */
  #waiters = [];
  /** @type {string | null} A change told during the last pass, for its frame. */
  #changed = null;
  /** The state string the current renderer started from. */
  #initial = '';

  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{ embedded: boolean }} options  embedded: in an iframe (a slide)
   */
  constructor(canvas, { embedded }) {
    super();
    /** The canvas; a fresh one replaces it when the renderer restarts after a pause. */
    this.canvas = canvas;
    this.embedded = embedded;
    this.ready = new Promise((resolve, reject) => {
      this.#resolveReady = resolve;
      this.#rejectReady = reject;
    });
    this.ready.catch(() => {}); // a page without WebGL2 rejects it; that is shown, not an uncaught error
  }

  /** A renderer is running and drawing (not paused, not stopped, not starting again). */
  get live() {
    return !!this.handle && !this.paused && !this.resuming && !this.stopped;
  }

  /** Frames drawn so far, counting on across restarts. */
  frames() {
    return this.#framesBefore + (this.handle && !this.paused && !this.resuming ? this.handle.frames() : 0);
  }

  /** The handle, or an error before the app has started. */
  need() {
    if (!this.handle) throw new Error('hypercam has not started');
    return this.handle;
  }

  pausedError() {
    return new Error(this.paused === 'offscreen'
      ? 'the view is paused while it is off-screen'
      : 'the view is paused: the browser took its WebGL context away (click the view to resume)');
  }

  /**
   * A new renderer on the canvas, from the state string `initial`.
   * @param {string} initial
   */
  async start(initial) {
    const handle = new WebHandle();
    this.handle = handle;
    this.#initial = initial;
    const current = () => this.handle === handle && !this.stopped;
    // Told during the app's pass: only noted here; the frame callback, after the pass, tells.
    handle.on_change((canonical) => {
      if (current()) this.#changed = canonical;
    });
    handle.on_frame(() => {
      if (current()) this.#frame();
    });
    handle.on_action((name) => setTimeout(() => current() && this.emit('action', name), 0));
    // From the panic hook: the instance is stopping, nothing may call into it before this task ends.
    handle.on_panic((message) => {
      if (this.panicMessage === null) this.panicMessage = message || 'the app panicked';
      setTimeout(() => this.panicked(), 0);
    });
    this.emit('starting', handle, this.canvas);
    await handle.start(this.canvas, initial);
  }

  /** After a panic: a renderer whose context went away is a paused view, else the app stops. */
  panicked() {
    if (this.panicMessage === null || this.stopped || this.paused) return;
    if (contextLost(this.canvas)) {
      this.pause('lost', { panicked: true });
      return;
    }
    this.emit('panic', this.panicMessage);
    this.stop(new Error(`hypercam panicked: ${this.panicMessage}`));
  }

  /**
   * The app stops for good: `ready` and every set() waiting reject with `error`.
   * @param {Error} error
   */
  stop(error) {
    if (this.stopped) return;
    this.stopped = true;
    this.#rejectReady(error);
    for (const w of this.#waiters.splice(0)) w.reject(error);
    this.emit('stop', error);
  }

  /**
   * Queues a state string; resolves with the report of the frame that drew it, rejects with
   * the parse error (nothing is queued then) or while the view is paused.
   * @param {string} s
   * @returns {Promise<any>}
   */
  set(s) {
    const h = this.need();
    if (this.paused || this.resuming) return Promise.reject(this.pausedError());
    this.emit('set');
    const error = h.set(String(s));
    if (error !== undefined && error !== null) return Promise.reject(new Error(error));
    const after = this.frames();
    // Until it is drawn, a change of the state is this set()'s, not the user's.
    this.pendingSets++;
    return new Promise((resolve, reject) => {
      const done = () => this.pendingSets--;
      this.#waiters.push({ after, resolve: (r) => (done(), resolve(r)), reject: (e) => (done(), reject(e)) });
    });
  }

  /**
   * Stops the renderer and keeps its state: the view is paused until resume().
   * @param {'lost' | 'offscreen'} reason
   * @param {{ panicked?: boolean }} [options]  panicked: the renderer died (its frame count is gone)
   */
  pause(reason, { panicked = false } = {}) {
    if (this.paused || this.stopped || !this.handle) return;
    this.paused = reason;
    this.pausedState = this.canonical !== null ? this.canonical : this.#initial;
    const h = this.handle;
    if (!panicked) this.#framesBefore += h.frames();
    try {
      h.destroy(); // no more frames on a dead context
    } catch {
      // a renderer that panicked may not come apart cleanly; it is dropped anyway
    }
    const error = this.pausedError();
    for (const w of this.#waiters.splice(0)) w.reject(error);
    this.emit('pause', reason, this.pausedState);
  }

  /** A new renderer on a fresh canvas with the paused state; rejects if it cannot start. */
  async resume() {
    if (!this.paused || this.resuming || this.stopped) return;
    this.resuming = true;
    this.emit('resuming');
    const fresh = /** @type {HTMLCanvasElement} */ (this.canvas.cloneNode(false)); // same id, label and attributes, no context
    fresh.removeAttribute('width');
    fresh.removeAttribute('height');
    this.canvas.replaceWith(fresh);
    this.canvas = fresh;
    try {
      this.handle.free(); // the stopped renderer's memory (wasm-bindgen's destructor)
    } catch {
      // freed already, or a renderer that panicked: left to the garbage collector
    }
    try {
      await this.start(this.pausedState);
    } catch (e) {
      this.resuming = false;
      throw e;
    }
    // Its first frame ends the pause (#frame).
  }

  /** After each of the app's frames. */
  #frame() {
    const h = this.handle;
    if (this.resuming) {
      this.resuming = false;
      const reason = this.paused;
      this.paused = null;
      this.emit('resume', reason);
    }
    if (this.paused) return;
    if (this.firstFrameMs === null) {
      this.firstFrameMs = performance.now();
      performance.mark('hypercam:first-frame');
      this.canonical = this.#changed ?? h.canonical(); // what 'ready' says is drawn
      this.#resolveReady();
      this.emit('ready');
    }
    if (this.#changed !== null) {
      this.canonical = this.#changed;
      this.#changed = null;
      this.emit('change', this.canonical, this.pendingSets === 0);
    }
    const frames = this.frames();
    const due = this.#waiters.filter((w) => frames > w.after);
    if (due.length) {
      this.#waiters = this.#waiters.filter((w) => frames <= w.after);
      // Each with what was drawn: the report of the frame's state.
      const report = JSON.parse(h.state());
      for (const w of due) w.resolve(report);
    }
    this.emit('frame');
  }
}
