// @ts-check
// prefers-reduced-motion is passed to the app, at start and when it changes: its animations then
// wait for their Play button.
import { Bindings } from './events.js';

export class Motion {
  #bindings = new Bindings();
  #query = typeof window.matchMedia === 'function' ? window.matchMedia('(prefers-reduced-motion: reduce)') : null;

  /** @param {import('./host.js').Host} host */
  constructor(host) {
    this.host = host;
  }

  bind() {
    const b = this.#bindings;
    b.add(this.host.on('starting', () => this.#apply()));
    if (this.#query) b.listen(this.#query, 'change', () => this.#apply());
  }

  unbind() {
    this.#bindings.release();
  }

  #apply() {
    if (this.host.handle && !this.host.stopped) this.host.handle.set_reduced_motion(!!(this.#query && this.#query.matches));
  }
}
