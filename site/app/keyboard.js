// @ts-check
// Keys (decisions 45, 48): in a slide the deck's keys (reveal.js's navigation keys, unmodified,
// not typed into a text field) are handed to the deck (`deck-key`: messages.js posts them, Esc
// also gives the focus back: focus.js); Tab always goes to the browser (eframe would keep it);
// while the Share overlay is open it has the keyboard; Ctrl+P prints the handout, Ctrl+S is the
// browser's.
import { Bindings } from './events.js';

/** reveal.js's key codes (js/controllers/keyboard.js) of the keys forwarded to the deck. */
const DECK_KEY_CODES = new Set([
  37, 38, 39, 40, // ArrowLeft, ArrowUp, ArrowRight, ArrowDown
  33, 34, // PageUp, PageDown
  32, 36, 35, // Space, Home, End
  78, 80, // N, P
  27, 79, // Esc, O: the overview
  70, // F: fullscreen
  66, 190, // B, period: pause (black screen)
]);

const TEXT_INPUTS = ['button', 'checkbox', 'radio', 'range', 'submit', 'reset'];
/** Whether a key event comes from the Exercise card (its fields and buttons): the app's keys stay out of it. */
const inCard = (e) => e.target instanceof Node && !!document.getElementById('exercise')?.contains(e.target);
const isTextEntry = (el) => !!el && (el.isContentEditable || el instanceof HTMLTextAreaElement || el instanceof HTMLSelectElement
  || (el instanceof HTMLInputElement && !TEXT_INPUTS.includes(el.type)));

export class Keyboard {
  #bindings = new Bindings();

  /**
   * @param {import('./host.js').Host} host
   * @param {{ share: import('./share.js').Share, print: () => void }} page
   *   the Share overlay (it has the keyboard while open), and printing the handout
   */
  constructor(host, { share, print }) {
    this.host = host;
    this.share = share;
    this.print = print;
  }

  /**
   * A key for the deck: in a slide, unmodified, not typed into a text field (nor Space on one
   * of the Exercise card's buttons, which presses it). @param {KeyboardEvent} e
   */
  isDeckKey(e) {
    return this.host.embedded && DECK_KEY_CODES.has(e.keyCode) && !e.shiftKey && !e.ctrlKey && !e.altKey && !e.metaKey
      && !e.isComposing && !isTextEntry(e.target) && !(e.key === ' ' && e.target instanceof HTMLButtonElement && inCard(e));
  }

  bind() {
    const b = this.#bindings;
    b.listen(window, 'keydown', (e) => this.#keydown(e), true);
    b.listen(window, 'keyup', (e) => {
      if (e.key === 'Tab' || this.isDeckKey(e) || this.share.open || inCard(e)) e.stopImmediatePropagation();
    }, true);
  }

  unbind() {
    this.#bindings.release();
  }

  /** @param {KeyboardEvent} e */
  #keydown(e) {
    if (e.key === 'Tab') {
      e.stopImmediatePropagation(); // not to eframe: the browser moves the focus on
      return;
    }
    if (inCard(e) && !this.isDeckKey(e)) {
      // Typed into the Exercise card: the field's and the form's (Enter checks), not eframe's,
      // which would turn the camera on an arrow key. The deck's keys on its buttons still go to
      // the deck (below): a lecturer who pressed Hint goes on to the next slide.
      e.stopImmediatePropagation();
      return;
    }
    if (this.share.open) {
      // The overlay has the keyboard: Esc closes it (it does not go to the deck), the rest is
      // the overlay's buttons' and fields'.
      e.stopImmediatePropagation();
      if (e.key === 'Escape') {
        e.preventDefault();
        this.share.close();
      }
      return;
    }
    // Ctrl+P and Ctrl+S are the browser's (eframe would swallow them: it prevents their default
    // for apps that take them): Ctrl+P prints the handout once its picture is ready, Ctrl+S
    // saves the page (the single offline file saves itself whole).
    const browserKey = (e.ctrlKey || e.metaKey) && !e.altKey && !e.shiftKey;
    if (browserKey && (e.key === 's' || e.key === 'S')) {
      e.stopImmediatePropagation();
      return;
    }
    if (browserKey && (e.key === 'p' || e.key === 'P') && this.host.handle && this.host.firstFrameMs !== null) {
      e.stopImmediatePropagation();
      e.preventDefault();
      this.print();
      return;
    }
    if (!this.isDeckKey(e)) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    this.host.emit('deck-key', { key: e.key, code: e.code, keyCode: e.keyCode });
  }
}
