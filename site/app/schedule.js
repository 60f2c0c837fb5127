// @ts-check
// When a change of the state reaches the URL (decision 69), with the clock and timers given, so
// a test drives time (tests/node/hash-schedule.test.mjs): at once if the last write is REST_MS
// old or more (a click), else when the state has rested REST_MS, and at the latest MAX_WAIT_MS
// after the change (a drag: ~30 writes in 30 s, under Safari's 100). A refused write is made
// again MAX_WAIT_MS later.

export const REST_MS = 250;
export const MAX_WAIT_MS = 1000;

/**
 * @typedef {{ now: () => number, setTimer: (fn: () => void, ms: number) => any, clearTimer: (id: any) => void }} Clock
 * @typedef {'written' | 'skipped' | 'refused'} Outcome
 *   what a write did: written; skipped (not now: the last write time stays as it was); refused
 *   (the browser said no: again MAX_WAIT_MS later)
 */

/** The browser's clock and timers. @type {Clock} */
export const browserClock = {
  now: () => performance.now(),
  setTimer: (fn, ms) => setTimeout(fn, ms),
  clearTimer: (id) => clearTimeout(id),
};

export class WriteSchedule {
  /** @type {any} the pending write's timer, null when none */
  #timer = null;
  /** When the pending write is due. */
  #due = 0;
  #lastWrite = -Infinity;
  /** @type {number | null} when the oldest change not written yet was made */
  #unwrittenSince = null;

  /**
   * @param {() => Outcome} write  writes the latest state
   * @param {Clock} [clock]
   */
  constructor(write, clock = browserClock) {
    this.write = write;
    this.clock = clock;
  }

  /**
   * The state changed: write it, now or later. A write due now is made by a timer of 0 ms, not
   * before this returns: a navigation of the user's whose hashchange is queued already goes first.
   */
  changed() {
    const now = this.clock.now();
    // A write already due goes ahead (it writes the latest state): a change right after a click
    // must not hold the click's write back.
    if (this.#timer !== null && this.#due <= now) return;
    if (this.#unwrittenSince === null) {
      this.#unwrittenSince = now;
      this.#due = now - this.#lastWrite >= REST_MS ? now : now + REST_MS;
    } else {
      this.#due = Math.min(now + REST_MS, this.#unwrittenSince + MAX_WAIT_MS);
    }
    this.#clear();
    this.#timer = this.clock.setTimer(() => this.#fire(), Math.max(0, this.#due - now));
  }

  /** Forgets the changes not written yet (a navigation of the user's wins over them). */
  cancel() {
    this.#clear();
    this.#unwrittenSince = null;
  }

  /** A write is waiting. */
  get pending() {
    return this.#timer !== null;
  }

  #clear() {
    if (this.#timer !== null) this.clock.clearTimer(this.#timer);
    this.#timer = null;
  }

  #fire() {
    this.#timer = null;
    this.#unwrittenSince = null;
    const now = this.clock.now();
    const outcome = this.write();
    if (outcome === 'skipped') return;
    this.#lastWrite = now;
    if (outcome === 'refused') {
      // Over the browser's limit of writes: the state is still the app's, the URL catches up.
      this.#due = now + MAX_WAIT_MS;
      this.#timer = this.clock.setTimer(() => this.#fire(), MAX_WAIT_MS);
    }
  }
}
