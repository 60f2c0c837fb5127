// @ts-check
// The app takes the keyboard only when the user gives it (decision 48). eframe 0.38 focuses
// its text input at start and the canvas after every pass while either has the focus: in a
// slide that would take the deck's keys, and pull them back after the audience clicked away.
// Both are element.focus() calls, so a guard lets them through only during a press on the
// canvas or while the app has the focus already (Tab in is the browser's own focusing). The
// text input leaves the tab order (Tab from the canvas would land on it and eframe would put
// the focus straight back). Esc in a slide gives the keyboard back to the deck.
import { Bindings } from './events.js';

export class Focus {
  #bindings = new Bindings();
  /** A pointer press on the canvas is being handled. */
  #pressing = false;
  #native = HTMLElement.prototype.focus;

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
  }

  /**
   * The canvas or eframe's hidden text input (which it inserts right after the canvas).
   * @param {unknown} el
   * @returns {el is HTMLElement}
   */
  isApp(el) {
    const canvas = this.host.canvas;
    return !!el && (el === canvas || (el instanceof HTMLInputElement && el.previousSibling === canvas));
  }

  /** The app has the keyboard. */
  appHasFocus() {
    return document.hasFocus() && this.isApp(document.activeElement);
  }

  bind() {
    const b = this.#bindings;
    const focus = this;
    const native = this.#native;
    HTMLElement.prototype.focus = function guardedFocus(options) {
      if (focus.isApp(this) && !focus.#pressing && !focus.appHasFocus()) return undefined; // not taken, see above
      return native.call(this, options);
    };
    b.add(() => { HTMLElement.prototype.focus = native; });

    const observer = new MutationObserver((records) => {
      for (const record of records) {
        for (const node of record.addedNodes) {
          if (node !== this.host.canvas && this.isApp(node)) node.tabIndex = -1;
        }
      }
    });
    observer.observe(document.body, { childList: true });
    b.add(() => observer.disconnect());

    b.listen(window, 'pointerdown', (e) => {
      if (e.target === this.host.canvas) this.#pressing = true;
    }, true);
    for (const type of ['pointerup', 'pointercancel']) {
      // After eframe's own listeners (which focus the canvas on a release) have run.
      b.listen(window, type, () => setTimeout(() => { this.#pressing = false; }, 0), true);
    }
    b.listen(window, 'blur', () => { this.#pressing = false; });
    // A drag the page ended (pointer.js): that release was not on the canvas, it gives no focus.
    b.add(this.host.on('release', () => { this.#pressing = false; }));
    b.add(this.host.on('deck-key', ({ keyCode }) => keyCode === 27 && this.giveBack()));
  }

  unbind() {
    this.#bindings.release();
  }

  /**
   * Focuses `el` as the user asked (the Share overlay closing gives the focus back to what had
   * it; the guard would refuse the canvas, whose turn it is, as a focus() nobody asked for).
   * @param {HTMLElement} el
   */
  restore(el) {
    this.#native.call(this.isApp(el) ? this.host.canvas : el);
  }

  /** Esc in a slide: the keyboard goes back to the deck. */
  giveBack() {
    this.#pressing = false;
    const active = /** @type {HTMLElement | null} */ (document.activeElement);
    if (active && active !== document.body && typeof active.blur === 'function') active.blur();
    try {
      window.parent.focus(); // allowed across origins (a WindowProxy's focus())
    } catch {
      // the plugin also moves the focus when it hears the Escape key message
    }
  }
}
