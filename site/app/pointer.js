// @ts-check
// Drags end cleanly (decision 50): a release outside a cross-site iframe never reaches eframe,
// which would go on turning the camera on mere hovering. So a drag also ends at a move with no
// button held, a blur, the page hidden or the view paused: a synthetic pointerup at the last
// position seen goes to eframe's document listener.
import { Bindings } from './events.js';

export class Pointer {
  #bindings = new Bindings();
  /** Buttons pressed on the canvas and not released yet. */
  #held = new Set();
  /** @type {{ clientX: number, clientY: number, pointerId: number }} */
  #last = { clientX: 0, clientY: 0, pointerId: 1 };

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
  }

  bind() {
    const b = this.#bindings;
    b.listen(window, 'pointerdown', (e) => {
      this.#last = e;
      if (e.target === this.host.canvas && e.pointerType !== 'touch') this.#held.add(e.button);
    }, true);
    b.listen(window, 'pointermove', (e) => {
      // Released elsewhere: the drag ends where it was last seen (where it left the iframe),
      // not where the pointer comes back.
      if (this.#held.size > 0 && e.pointerType !== 'touch' && e.buttons === 0) this.endDrag();
      this.#last = e;
    }, true);
    for (const type of ['pointerup', 'pointercancel']) {
      b.listen(window, type, (e) => {
        this.#last = e;
        this.#held.delete(e.button);
      }, true);
    }
    const end = () => this.endDrag();
    b.listen(window, 'blur', end);
    b.listen(window, 'pagehide', end);
    b.listen(document, 'visibilitychange', () => document.hidden && this.endDrag());
    b.add(this.host.on('pause', end));
  }

  unbind() {
    this.#bindings.release();
  }

  /** Releases, for eframe, every button still held on the canvas. */
  endDrag() {
    if (this.#held.size === 0) return;
    const buttons = [...this.#held];
    this.#held.clear();
    this.host.emit('release');
    const { clientX, clientY, pointerId } = this.#last;
    for (const button of buttons) {
      document.dispatchEvent(new PointerEvent('pointerup', {
        bubbles: true,
        cancelable: true,
        clientX,
        clientY,
        pointerId,
        pointerType: 'mouse',
        isPrimary: true,
        button,
        buttons: 0,
      }));
    }
  }
}
