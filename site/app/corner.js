// @ts-check
// "Open in Hypercam ↗": with the panel hidden (panel=none, in a slide) a link in the top right
// corner to the full app in the current state, its panel back (the handle's link_state). The
// app is told the corner the link takes (set_corner, CSS px), so the views' captions clear it:
// its margin box, the link and the room a caption keeps from it (style.css, .corner-link).
import { Bindings } from './events.js';
import { stateUrl } from './location.js';

export class Corner {
  #bindings = new Bindings();
  /** @type {string | null} The size last told to the app, "w x h". */
  #told = null;

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
    this.link = /** @type {HTMLAnchorElement} */ (document.getElementById('open-full'));
  }

  bind() {
    const b = this.#bindings;
    const host = this.host;
    b.add(host.on('starting', () => {
      this.#told = null;
      this.#tell();
    }));
    for (const event of ['ready', 'published', 'resume']) b.add(host.on(event, () => this.update()));
    b.add(host.on('pause', () => { this.link.hidden = true; }));
    b.listen(window, 'resize', () => this.#tell());
  }

  unbind() {
    this.#bindings.release();
  }

  /** Shows the link, to the state drawn, while the app shows no panel; hides it otherwise. */
  update() {
    const h = this.host;
    if (!h.live || h.firstFrameMs === null) return;
    const show = h.handle.panel_mode() === 'none';
    if (show) {
      const href = stateUrl(h.handle.link_state());
      if (this.link.href !== href) this.link.href = href;
    }
    if (this.link.hidden === show) this.link.hidden = !show;
  }

  /**
   * The corner the link takes, from the canvas's top right to the far corner of the link's
   * margin box, CSS px (measured while hidden too: shown for a moment without being seen).
   */
  measure() {
    const link = this.link;
    const hidden = link.hidden;
    if (hidden) {
      link.style.visibility = 'hidden';
      link.hidden = false;
    }
    const r = link.getBoundingClientRect();
    const c = this.host.canvas.getBoundingClientRect();
    const style = getComputedStyle(link);
    const width = c.right - r.left + (parseFloat(style.marginLeft) || 0);
    const height = r.bottom - c.top + (parseFloat(style.marginBottom) || 0);
    if (hidden) {
      link.hidden = true;
      link.style.visibility = '';
    }
    return { width: Math.max(0, width), height: Math.max(0, height) };
  }

  /** Tells the app the corner, when it changed. */
  #tell() {
    const h = this.host;
    if (!h.handle || h.stopped) return;
    const { width, height } = this.measure();
    const told = `${width} x ${height}`;
    if (told === this.#told) return;
    this.#told = told;
    h.handle.set_corner(width, height);
  }
}
