// @ts-check
// The embedding page (decision 49; README, "Messages"): JSON strings with the parent window,
// like reveal.js's. Requests `set`, `state`, `pixelRatio` are answered with a `callback` (with
// the request's `id`); the app posts `ready`, `statechanged` (with each hash write), `key` and
// reveal's own `triggerKey` for a deck key, `paused` and `resumed`, and `answer` (an exercise's
// answer marked, posted by exercise.js: `answer`, `verdict`, `state`). Anything else is ignored.
// The page posts to '*' and listens to its parent only, comparing no origins (file:// decks).
import { Bindings } from './events.js';
import { errorText } from './host.js';

/**
 * A hypercam request from a message's data, or null (not JSON, not ours).
 * @param {unknown} data
 */
export function parseRequest(data) {
  if (typeof data !== 'string' || !data.startsWith('{')) return null;
  let msg;
  try {
    msg = JSON.parse(data);
  } catch {
    return null;
  }
  if (!msg || typeof msg !== 'object' || msg.namespace !== 'hypercam' || typeof msg.method !== 'string') return null;
  return msg;
}

export class Messages {
  #bindings = new Bindings();
  /** @type {string | null} The state the parent was last told of. */
  #posted = null;

  /**
   * @param {import('./host.js').Host} host
   * @param {{ notice: import('./notice.js').Notice, scale: import('./scale.js').Scale }} page
   */
  constructor(host, { notice, scale }) {
    this.host = host;
    this.notice = notice;
    this.scale = scale;
  }

  bind() {
    const b = this.#bindings;
    const host = this.host;
    if (!host.embedded) return;
    b.listen(window, 'message', (e) => {
      if (e.source !== window.parent) return;
      const request = parseRequest(e.data);
      if (request) this.#request(request);
    });
    b.add(host.on('ready', () => {
      this.#posted = host.canonical;
      this.post({ namespace: 'hypercam', eventName: 'ready', state: host.canonical });
    }));
    // Not before 'ready' (which carries the state): the deck hears of a change only after it.
    b.add(host.on('published', (state) => {
      if (host.firstFrameMs === null || state === this.#posted) return;
      this.#posted = state;
      this.post({ namespace: 'hypercam', eventName: 'statechanged', state });
    }));
    b.add(host.on('deck-key', ({ key, code, keyCode }) => {
      this.post({ method: 'triggerKey', args: [keyCode] });
      this.post({ namespace: 'hypercam', eventName: 'key', key, code, keyCode });
    }));
    b.add(host.on('pause', (reason, state) => this.post({ namespace: 'hypercam', eventName: 'paused', reason, state })));
    b.add(host.on('resume', (reason) => this.post({ namespace: 'hypercam', eventName: 'resumed', reason, state: host.handle.canonical() })));
  }

  unbind() {
    this.#bindings.release();
  }

  /** Posts `message` to the embedding page (only in an iframe). @param {object} message */
  post(message) {
    if (this.host.embedded) window.parent.postMessage(JSON.stringify(message), '*');
  }

  #answer(request, body) {
    const reply = { namespace: 'hypercam', eventName: 'callback', method: request.method, ...body };
    if (request.id !== undefined) reply.id = request.id;
    this.post(reply);
  }

  async #request(request) {
    const host = this.host;
    const args = Array.isArray(request.args) ? request.args : [];
    try {
      if (request.method === 'set') {
        if (typeof args[0] !== 'string') throw new Error('set takes one state string: {method: "set", args: [STATE]}');
        await host.ready;
        try {
          await host.set(args[0]);
        } catch (e) {
          if (!host.paused && !host.resuming) this.notice.show(`The slide asked for a bad state (${errorText(e)}); showing the previous state instead.`);
          throw e;
        }
        this.#answer(request, { result: host.handle.canonical() });
      } else if (request.method === 'state') {
        await host.ready;
        this.#answer(request, { result: JSON.parse(host.need().state()) });
      } else if (request.method === 'pixelRatio') {
        const n = Number(args[0]);
        if (!(n > 0 && n <= 8)) throw new Error('pixelRatio takes one number in (0, 8]');
        this.scale.request(n);
        this.#answer(request, { result: this.scale.pixelRatio() });
      } else {
        throw new Error(`unknown method "${request.method}" (set, state, pixelRatio)`);
      }
    } catch (e) {
      this.#answer(request, { error: errorText(e) });
    }
  }
}
