// @ts-check
// The conventions module (issue 22, decision 87): the code that builds the camera in each
// system's library, and "Which convention is this?", are a wasm module of their own
// (web/conventions/), which the first view does not fetch. The conventions view asks for it
// (the action `load-conventions`) the first time it shows code or is asked; this loads it once
// and hands its two functions to the app, which draws them in the view.
import { Bindings } from './events.js';
import { errorText } from './host.js';
import { loadWasm } from './lazy.js';

export class ConventionsModule {
  #bindings = new Bindings();

  /**
   * @param {import('./host.js').Host} host
   * @param {{ notice: import('./notice.js').Notice }} page  notice: says when it cannot load
   */
  constructor(host, { notice }) {
    this.host = host;
    this.notice = notice;
  }

  /** @type {typeof import('../pkg/hypercam_conventions.js') | null} The module, once it is ready. */
  ready = null;

  /** The module, loading it the first time. */
  load = loadWasm(() => import('../pkg/hypercam_conventions.js'), (m) => {
    this.ready = m;
  });

  bind() {
    const b = this.#bindings;
    b.add(this.host.on('action', (name) => {
      if (name === 'load-conventions') this.give();
    }));
    // A new handle (the app started again after a lost context) is given it again.
    b.add(this.host.on('ready', () => {
      if (this.ready) this.#hand(this.ready);
    }));
  }

  unbind() {
    this.#bindings.release();
  }

  /** Loads the module (once) and hands it to the app. */
  give() {
    this.load().then((m) => this.#hand(m), (e) => this.notice.show(`The conventions' code could not be loaded (${errorText(e)}).`));
  }

  /** @param {typeof import('../pkg/hypercam_conventions.js')} m */
  #hand(m) {
    if (this.host.live) this.host.handle.set_conventions(m.snippet, m.which);
  }
}
