// @ts-check
// The picture of the current state as a PNG: what `hypercam.png()` returns, the *Save
// picture* button and the S key download, and the print handout shows. The picture module
// (web/picture/, a wasm module of its own) renders it with the CLI's own renderer (tiny-skia),
// so its bytes are those of `hypercam render STATE --size WxH [--scale S]` for the same
// canonical state; it also makes Share's QR code. The first view never loads it (decision 79):
// it is fetched on first use, or when the page is idle after its first frame. An exercise's
// picture has its card below the views, whose words the exercise module says (decision 85).
import { font } from '../pkg/hypercam_web.js';
import { Bindings } from './events.js';
import { loadWasm } from './lazy.js';

/** How long the page waits for an idle moment before it prefetches the module anyway, ms. */
const IDLE_TIMEOUT_MS = 5000;

/**
 * The picture module, fetched and instantiated at most once (a failed load is tried again at
 * the next use).
 */
export class PictureModule {
  #bindings = new Bindings();
  /** @type {typeof import('../pkg/hypercam_picture.js') | null} The module, once it is ready (for the browser's own Print, which cannot wait). */
  ready = null;

  /**
   * @param {import('./host.js').Host} host
   * @param {{ prefetch: boolean, cards: import('./exercise.js').Exercises }} options  prefetch:
   *   load it when the page is idle after its first frame; cards: an exercise's card, for its picture
   */
  constructor(host, { prefetch, cards }) {
    this.host = host;
    this.prefetch = prefetch;
    this.cards = cards;
  }

  bind() {
    if (!this.prefetch) return;
    this.#bindings.add(this.host.on('ready', () => {
      const load = () => this.load().catch(() => {}); // the first use says why, if it fails again
      if (typeof window.requestIdleCallback === 'function') window.requestIdleCallback(load, { timeout: IDLE_TIMEOUT_MS });
      else setTimeout(load, 0);
    }));
  }

  unbind() {
    this.#bindings.release();
  }

  /** The module, loading it the first time. */
  load = loadWasm(() => import('../pkg/hypercam_picture.js'), (m) => {
    // The module has no font of its own: the app's wasm hands over its copy.
    m.install_font(font());
    this.ready = m;
  });

  /**
   * The PNG of the state `canonical`, its exercise's card included; rejects with the reason for
   * bad arguments, or for an exercise that cannot be posed.
   * @param {string} canonical
   * @param {string | undefined} exercise  the exercise's own keys (the handle's exercise() for this state)
   * @param {{ width: number, height: number, scale: number | undefined }} size
   */
  async png(canonical, exercise, { width, height, scale }) {
    const [m, card] = await Promise.all([this.load(), this.cards.card(canonical, exercise)]);
    return m.png(canonical, card, width, height, scale);
  }

  /**
   * The same, made now (in this task), or null while a module it needs is not loaded yet.
   * @param {string} canonical
   * @param {string | undefined} exercise
   * @param {{ width: number, height: number, scale: number | undefined }} size
   */
  pngNow(canonical, exercise, { width, height, scale }) {
    const card = this.cards.cardNow(canonical, exercise);
    if (!this.ready || card === null) return null;
    return this.ready.png(canonical, card, width, height, scale);
  }

  /** The QR code of `text` (Share). @param {string} text */
  async qr(text) {
    return (await this.load()).qr(text);
  }
}

/** A 1080p slide, unless asked otherwise (also the print handout's picture). */
export const DEFAULT_SIZE = { width: 1920, height: 1080 };

/**
 * The arguments of `png({width, height, scale})`, checked here because the wasm takes whole
 * numbers of pixels (JavaScript would wrap a negative or round a fraction silently). The
 * ranges themselves are checked in the wasm, which names the bad one.
 * @param {unknown} options
 * @returns {{ width: number, height: number, scale: number | undefined }}
 */
export function pictureOptions(options) {
  if (options === undefined || options === null) options = {};
  if (typeof options !== 'object') throw new TypeError('png() takes an object: png({width, height, scale})');
  const o = /** @type {Record<string, unknown>} */ (options);
  for (const key of Object.keys(o)) {
    if (!['width', 'height', 'scale'].includes(key)) throw new TypeError(`png(): unknown option "${key}" (width, height, scale)`);
  }
  /** @param {'width' | 'height'} name */
  const side = (name) => {
    const v = o[name] === undefined ? DEFAULT_SIZE[name] : o[name];
    if (typeof v !== 'number' || !Number.isInteger(v)) throw new TypeError(`png(): ${name} ${String(v)} is not a whole number of pixels`);
    if (v < 0 || v > 2 ** 32 - 1) throw new RangeError(`png(): ${name} ${v} is not a whole number of pixels from 16 to 4096`);
    return v;
  };
  const width = side('width');
  const height = side('height');
  let scale;
  if (o.scale !== undefined) {
    if (typeof o.scale !== 'number') throw new TypeError(`png(): scale ${String(o.scale)} is not a number`);
    scale = o.scale;
  }
  return { width, height, scale };
}

/**
 * The file name of a saved picture: after the lesson (`hypercam-euler.png`), or
 * `hypercam.png` for the free camera.
 * @param {string | undefined} lesson  the lesson's name (the handle's lesson())
 */
export function pictureName(lesson) {
  return lesson ? `hypercam-${lesson}.png` : 'hypercam.png';
}

/**
 * Downloads `bytes` as a file called `name` (a click on a link to a blob: URL, which the
 * browser saves instead of opening).
 * @param {Uint8Array} bytes
 * @param {string} name
 */
export function download(bytes, name) {
  const url = URL.createObjectURL(new Blob([/** @type {BlobPart} */ (bytes)], { type: 'image/png' }));
  const link = document.createElement('a');
  link.href = url;
  link.download = name;
  link.hidden = true;
  document.body.append(link);
  link.click();
  link.remove();
  // The download has its own copy once it started; a minute is ample for a slow disk.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
