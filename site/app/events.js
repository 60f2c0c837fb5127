// @ts-check
// The host's events (host.js lists them), and what a controller's bind() adds.

export class Emitter {
  /** @type {Map<string, Set<(...args: any[]) => void>>} */
  #listeners = new Map();

  /**
   * Calls `fn` with the event's arguments each time `name` is emitted; returns what undoes it.
   * @param {string} name
   * @param {(...args: any[]) => void} fn
   */
  on(name, fn) {
    if (!this.#listeners.has(name)) this.#listeners.set(name, new Set());
    this.#listeners.get(name).add(fn);
    return () => this.#listeners.get(name).delete(fn);
  }

  /**
   * @param {string} name
   * @param {...any} args
   */
  emit(name, ...args) {
    for (const fn of [...(this.#listeners.get(name) || [])]) fn(...args);
  }
}

/**
 * What a controller's bind() adds and its unbind() takes away again: DOM listeners and the
 * host's, each undone by the function `add` is given.
 */
export class Bindings {
  /** @type {(() => void)[]} */
  #undo = [];

  /** Keeps `undo` for release(). @param {() => void} undo */
  add(undo) {
    this.#undo.push(undo);
  }

  /**
   * `target.addEventListener(type, fn, options)`, removed again by release().
   * @param {EventTarget} target
   * @param {string} type
   * @param {(e: any) => void} fn
   * @param {boolean | AddEventListenerOptions} [options]
   */
  listen(target, type, fn, options) {
    target.addEventListener(type, fn, options);
    this.add(() => target.removeEventListener(type, fn, options));
  }

  /** Undoes everything added, newest first. */
  release() {
    for (const undo of this.#undo.splice(0).reverse()) undo();
  }
}
