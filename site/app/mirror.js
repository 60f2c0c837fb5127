// @ts-check
// The screen-reader mirror: the lesson's title and text, the numbers panel and what the panel
// answered (the conventions view's "which convention?", a refused typed value) in a visually
// hidden polite live region (#sr-mirror), at most twice a second, a node's text set only when
// it changed (so only that is announced).
import { Bindings } from './events.js';

const $ = (id) => document.getElementById(id);
const INTERVAL_MS = 500;
/** What the panel says (layout().said) that the mirror reads out: answers, not the code. */
const SAID = ['which-answer', 'conv-error'];

/** The title of the free camera (no lesson), for the mirror and the handout. */
export const FREE_CAMERA_TITLE = 'Hypercam: the camera and its orientation on the hypersphere';

/**
 * The registry's entry ({name, title, text, …}) of the lesson the app shows, null for none.
 * @param {import('../pkg/hypercam_web.js').WebHandle} handle
 * @param {Map<string, any>} texts  name → entry, filled from handle.lessons() when empty
 */
export function lessonInfo(handle, texts) {
  if (texts.size === 0) for (const l of JSON.parse(handle.lessons())) texts.set(l.name, l);
  const name = handle.lesson();
  return (name && texts.get(name)) || null;
}

/** Sets a node's text only when it changed. */
function setText(node, text) {
  if (node.textContent !== text) node.textContent = text;
}

export class Mirror {
  #bindings = new Bindings();
  #last = -Infinity;
  /** @type {any} a trailing update, when a frame came too soon after the last one */
  #timer = null;
  /** @type {string | null | undefined} */
  #lesson = undefined;
  /** @type {string | null} */
  #numbers = null;
  /** @type {Map<string, any>} */
  #texts = new Map();

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
  }

  bind() {
    const b = this.#bindings;
    b.add(this.host.on('frame', () => this.#schedule()));
    b.add(() => clearTimeout(this.#timer));
  }

  unbind() {
    this.#bindings.release();
  }

  /** At most every INTERVAL_MS, and once more after the last frame of a burst. */
  #schedule() {
    if (this.#timer !== null) return;
    const wait = this.#last + INTERVAL_MS - performance.now();
    if (wait <= 0) this.update();
    else this.#timer = setTimeout(() => {
      this.#timer = null;
      this.update();
    }, wait);
  }

  update() {
    const h = this.host;
    if (!h.live) return;
    this.#last = performance.now();
    const lesson = h.handle.lesson() ?? null;
    if (lesson !== this.#lesson) {
      this.#lesson = lesson;
      const info = lessonInfo(h.handle, this.#texts);
      setText($('sr-title'), info ? `Hypercam lesson: ${info.title}` : FREE_CAMERA_TITLE);
      setText($('sr-text'), info ? info.text : '');
    }
    const said = JSON.parse(h.handle.layout()).said || {};
    setText($('sr-said'), SAID.map((k) => said[k]).filter(Boolean).join(' '));
    const numbers = h.handle.numbers();
    if (numbers === this.#numbers) return;
    this.#numbers = numbers;
    const rows = JSON.parse(numbers || 'null') || [];
    const list = $('sr-numbers');
    while (list.children.length > rows.length * 2) list.lastElementChild.remove();
    rows.forEach(([label, text], i) => {
      let dt = list.children[2 * i];
      let dd = list.children[2 * i + 1];
      if (!dt) {
        dt = list.appendChild(document.createElement('dt'));
        dd = list.appendChild(document.createElement('dd'));
      }
      setText(dt, String(label));
      setText(dd, String(text));
    });
  }
}
