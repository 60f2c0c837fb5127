// @ts-check
// The *Share* overlay: the link to the current state as a QR code large enough to scan from
// the back of a hall (at a projector's 1280 × 720 each module is at least 8 px: a phone
// reads it from some 10 m), the link itself, *Copy link* and *Copy embed code* (the iframe
// snippet for a slide, with panel=none). The S key's sibling: L opens it, Esc or Close shuts
// it. The QR code's modules come from the picture module (web/picture/src/qr.rs, the `qrcode` crate); this
// file only draws them, each module a square of whole device pixels. The states to share come
// from the app too (the link without panel=, the embed with panel=none: decision 61).
import { Bindings } from './events.js';
import { stateUrl } from './location.js';

const $ = (id) => document.getElementById(id);

/** The QR code's margin, in modules: the standard's quiet zone. */
const QUIET = 4;
/** The smallest module this overlay aims for, CSS px (the back row at 1280 × 720). */
export const MIN_MODULE_PX = 8;

/**
 * The iframe snippet of a slide showing `url`.
 * @param {string} url
 */
export function embedCode(url) {
  const attr = url.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
  return `<iframe src="${attr}" width="960" height="540" style="border:0" allow="fullscreen" title="Hypercam"></iframe>`;
}

/** The narrowest the link's column beside the code gets, CSS px (it scrolls within itself). */
const TEXT_MIN_PX = 200;

/** The module size in CSS px that fits a code of `side` modules (plus margins) in the window. */
function modulePx(side) {
  // The code comes first: on a landscape screen (a projector, a slide's frame) it takes the
  // whole height, the link and the buttons the width left beside it; on a portrait one (a
  // phone) the width, the link below it.
  const { innerWidth: w, innerHeight: h } = window;
  const room = w >= h ? Math.min(h - 32, w - 48 - TEXT_MIN_PX) : Math.min(w - 32, h * 0.6);
  return Math.max(1, Math.floor(room / (side + 2 * QUIET)));
}

/**
 * Draws the QR code on the overlay's canvas: `modules` is side × side bytes, 1 dark.
 * @param {Uint8Array} modules
 */
function drawCode(modules) {
  const side = Math.round(Math.sqrt(modules.length));
  const px = modulePx(side);
  const ratio = window.devicePixelRatio || 1;
  // Whole device pixels per module, so no module is blurred into its neighbours.
  const device = Math.max(1, Math.floor(px * ratio));
  const canvas = /** @type {HTMLCanvasElement} */ ($('share-qr'));
  const total = (side + 2 * QUIET) * device;
  canvas.width = total;
  canvas.height = total;
  canvas.style.width = `${total / ratio}px`;
  canvas.style.height = `${total / ratio}px`;
  const g = canvas.getContext('2d');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, total, total);
  g.fillStyle = '#000000';
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) {
      if (modules[y * side + x]) g.fillRect((x + QUIET) * device, (y + QUIET) * device, device, device);
    }
  }
  canvas.dataset.modules = String(side);
  canvas.dataset.modulePx = String(device / ratio);
  return device / ratio;
}

export class Share {
  #bindings = new Bindings();
  /** @type {Element | null} The element that had the focus before, given it back on close. */
  #opener = null;
  /** How many times the overlay was opened: a QR code made for an earlier opening is not drawn. */
  #shown = 0;

  /**
   * @param {(el: HTMLElement) => void} giveFocus  gives the focus back to `el` when the overlay
   *   closes (focus.js: the canvas takes it only from the guard's own door)
   */
  constructor(giveFocus) {
    this.giveFocus = giveFocus;
  }

  bind() {
    const b = this.#bindings;
    b.listen($('share-close'), 'click', () => this.close());
    b.listen($('share-copy-link'), 'click', () => copy(/** @type {HTMLInputElement} */ ($('share-link'))));
    b.listen($('share-copy-embed'), 'click', () => copy(/** @type {HTMLTextAreaElement} */ ($('share-embed'))));
    // A click on the dimmed backdrop (not on the card) closes it too.
    b.listen($('share'), 'click', (e) => {
      if (e.target === $('share')) this.close();
    });
  }

  unbind() {
    this.#bindings.release();
  }

  /** Is the overlay shown? */
  get open() {
    return !$('share').hidden;
  }

  /**
   * Opens the overlay for the states `link` (to open in a tab) and `embed` (for a slide);
   * `qr(text)` gives the QR code's modules (it rejects for a text too long for any QR code):
   * the link and the embed code are there at once, the code as soon as it is made (the
   * picture module's first use fetches it). Resolves when the code is drawn (or why not said).
   * @param {{ link: string, embed: string }} states
   * @param {(text: string) => Promise<Uint8Array>} qr
   */
  async show({ link: linkState, embed }, qr) {
    const link = stateUrl(linkState);
    const linkField = /** @type {HTMLInputElement} */ ($('share-link'));
    const embedField = /** @type {HTMLTextAreaElement} */ ($('share-embed'));
    linkField.value = link;
    embedField.value = embedCode(stateUrl(embed));
    $('share-status').textContent = '';
    const notes = [];
    if (location.protocol === 'file:') {
      notes.push('This link is a file on this computer: others cannot open it. Put the site on a web server (npm run build writes it) to share it.');
    }
    const say = () => {
      $('share-note').textContent = notes.join(' ');
      $('share-note').hidden = notes.length === 0;
    };
    $('share-qr').hidden = true;
    say();
    $('share').hidden = false;
    if (!this.#opener) this.#opener = document.activeElement;
    // Without scrolling: in a small frame the column would scroll the code's neighbour away.
    $('share-close').focus({ preventScroll: true });
    const shown = ++this.#shown;
    let modules = null;
    try {
      modules = await qr(link);
    } catch (e) {
      notes.push(String(e && e.message ? e.message : e));
    }
    // Closed, or opened again for another state, while the code was being made.
    if (shown !== this.#shown || !this.open) return;
    if (modules) {
      const px = drawCode(modules);
      $('share-qr').hidden = false;
      if (px < MIN_MODULE_PX) notes.push(`The code's squares are ${px} px here: too small for the back row. A larger window, or a shorter state, makes them larger.`);
    }
    say();
  }

  close() {
    if (!this.open) return;
    $('share').hidden = true;
    const back = /** @type {HTMLElement | null} */ (this.#opener);
    this.#opener = null;
    if (back && typeof back.focus === 'function') this.giveFocus(back);
  }
}

/**
 * Copies a field's text: the Clipboard API where it is allowed (a secure page, or an iframe
 * given `clipboard-write`), else the field selected and the browser's copy command.
 * @param {HTMLInputElement | HTMLTextAreaElement} field
 */
async function copy(field) {
  const status = $('share-status');
  try {
    await navigator.clipboard.writeText(field.value);
    status.textContent = 'Copied.';
    return;
  } catch {
    // not allowed here: the selection below
  }
  field.focus();
  field.select();
  let copied = false;
  try {
    copied = document.execCommand('copy');
  } catch {
    copied = false;
  }
  status.textContent = copied ? 'Copied.' : 'Selected: press Ctrl+C (⌘C) to copy.';
}
