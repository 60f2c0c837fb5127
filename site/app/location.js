// @ts-check
// The URL hash <-> the state (decisions 24, 53, 69; reveal.js's location.js). The hash at
// load is the first state (main.js), a hash the user goes to is set(), and the app's changes go
// back with history.replaceState (no history entries) when WriteSchedule says. The user's hash
// wins: no write until it is drawn, none over one whose hashchange has not arrived yet, and a
// refused one stays as typed until the next navigation or a change made in the app. Each write
// is `published` on the host (the deck hears of it, the corner link follows).
import { Bindings } from './events.js';
import { WriteSchedule } from './schedule.js';

/** The state string in the URL hash, as typed: the state parser percent-decodes it itself. */
export const hashState = () => location.hash.slice(1);

/**
 * The page's address with `state` as its hash (its own characters, percent-encoded only where
 * a URL needs it).
 * @param {string} state
 * @param {string} [href] the page's address (location.href)
 */
export function stateUrl(state, href = location.href) {
  const url = new URL(href);
  url.hash = state === '' ? '' : encodeURI(state);
  return url.href;
}

/** The state string of a URL's hash, as typed (the hash a hashchange went to). */
function hashOfUrl(url) {
  const i = String(url).indexOf('#');
  return i < 0 ? '' : String(url).slice(i + 1);
}

export class Location {
  #bindings = new Bindings();
  /** Hash navigations by the user whose state is not drawn yet: the page writes no hash meanwhile. */
  #navigations = 0;
  /** The user's latest hash was refused: it stays as typed. */
  #refused = false;
  /**
   * The hash as the page last saw it: written, or gone to (a hashchange handled). Another one in
   * the address bar is a navigation whose hashchange is still on its way (a busy page may run a
   * timer first): the page writes nothing over it.
   */
  #seen = hashState();

  /**
   * @param {import('./host.js').Host} host
   * @param {import('./notice.js').Notice} notice
   * @param {import('./schedule.js').Clock} [clock]
   */
  constructor(host, notice, clock = undefined) {
    this.host = host;
    this.notice = notice;
    this.schedule = new WriteSchedule(() => this.#write(), clock);
  }

  bind() {
    const b = this.#bindings;
    b.add(this.host.on('change', (_canonical, byUser) => {
      // A change the user made in the app (a drag, a control) ends a refused hash's hold.
      if (byUser) this.#refused = false;
      this.schedule.changed();
    }));
    b.listen(window, 'hashchange', (e) => {
      this.#seen = hashOfUrl(e.newURL);
      this.#navigated(this.#seen);
    });
    b.add(() => this.schedule.cancel());
  }

  unbind() {
    this.#bindings.release();
  }

  /** @returns {import('./schedule.js').Outcome} */
  #write() {
    // A user's navigation is on its way, or was refused and stays as typed: writing the state
    // now would undo it.
    if (this.#navigations > 0 || this.#refused || hashState() !== this.#seen) return 'skipped';
    const canonical = this.host.canonical;
    const target = stateUrl(canonical);
    let outcome = /** @type {import('./schedule.js').Outcome} */ ('written');
    try {
      if (target !== location.href) history.replaceState(history.state, '', target);
      this.#seen = hashState();
    } catch {
      outcome = 'refused'; // over the browser's limit of writes (Safari): again a second later
    }
    this.host.emit('published', canonical);
    return outcome;
  }

  /** The user went to a URL whose hash is `s` (location.hash may already hold a later write). */
  #navigated(s) {
    const host = this.host;
    if (!host.handle || host.stopped) return;
    // A new navigation: the notice of an older one is out of date, also when it goes back to
    // the state on screen.
    this.notice.show('');
    this.#refused = false;
    if (s === host.canonical) return;
    if (host.paused) {
      host.pausedState = s; // the URL is the state: shown when the view resumes
      return;
    }
    // The user's navigation wins over the page's pending write of an older state (during Play
    // the state changes every frame).
    this.schedule.cancel();
    this.#navigations++;
    host
      .set(s)
      .catch((e) => {
        this.#refused = true;
        this.notice.show(`Bad state in the URL (${e.message}); showing the previous state instead.`);
      })
      .finally(() => {
        this.#navigations--;
        // Bring the hash to the canonical form of what is drawn (a refused one stays as typed).
        if (this.#navigations === 0 && host.canonical !== hashState()) this.schedule.changed();
      });
  }
}
