// @ts-check
// What the page says over the canvas: loading until the first frame, a panic's message, no
// WebGL2 (with the picture rendered at build time), and the notices: the page's own (a bad
// hash or a bad state from the deck) until the state changes, else the app's while its panel,
// where the app shows it, is not open.
import { Bindings } from './events.js';

const $ = (id) => document.getElementById(id);

export class Notice {
  #bindings = new Bindings();
  /** The page's own notice ("" when none). */
  #page = '';
  /** @type {string | null} The text shown. */
  #shown = null;

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
  }

  bind() {
    const b = this.#bindings;
    const host = this.host;
    const hideLoading = () => { $('loading').hidden = true; };
    b.add(host.on('ready', hideLoading));
    b.add(host.on('pause', hideLoading));
    // A new state asked for: the page's notice about an older one is out of date (a bad one
    // sets its own again where it is refused).
    b.add(host.on('set', () => this.#page && this.show('')));
    // A change the user made in the app makes the page's notice old news (shown at the frame);
    // a change by a set() still on its way does not (a good hash then a bad one in one frame).
    b.add(host.on('change', (_canonical, byUser) => {
      if (byUser) this.#page = '';
    }));
    b.add(host.on('frame', () => this.update()));
    b.add(host.on('panic', (message) => this.#panic(message)));
  }

  unbind() {
    this.#bindings.release();
  }

  /** The notice shown to the user ("" when none): the page's, else the app's. */
  text() {
    const h = this.host;
    return this.#page || (h.handle ? h.handle.notice() : '');
  }

  /**
   * Shows the page's own notice (`''`: none).
   * @param {string} text
   */
  show(text) {
    this.#page = text;
    this.update();
  }

  update() {
    const h = this.host;
    const app = h.live ? h.handle.notice() : '';
    const text = this.#page || (app && h.handle.panel_mode() !== 'open' ? app : '');
    if (text === this.#shown) return;
    this.#shown = text;
    $('notice').textContent = text;
    $('notice').hidden = text === '';
  }

  /** @param {string} message */
  #panic(message) {
    $('loading').hidden = true;
    $('panic-message').textContent = message || 'unknown error';
    $('panic').hidden = false;
    this.host.canvas.hidden = true;
  }

  /**
   * The app could not start: its message instead of the canvas.
   * @param {string} message
   */
  failed(message) {
    if (this.host.stopped) return;
    this.#panic(message);
    this.host.stop(new Error(`hypercam panicked: ${message}`));
  }

  /**
   * No WebGL2: the explanation, the state of the address and the picture rendered at build time.
   * @param {string} reason
   * @param {string} state
   */
  noWebGL(reason, state) {
    if (this.host.stopped) return;
    $('loading').hidden = true;
    this.host.canvas.hidden = true;
    if (reason) $('nowebgl-reason').append(` (${reason})`);
    $('nowebgl-state').textContent = state === '' ? "'' (the default state)" : `'${state}'`;
    const img = /** @type {HTMLImageElement} */ ($('fallback'));
    img.src = img.dataset.src; // loaded only when shown
    $('nowebgl').hidden = false;
    this.host.stop(new Error(`WebGL2 is not available${reason ? ': ' + reason : ''}`));
  }
}
