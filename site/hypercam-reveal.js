// @ts-check
/*
 * hypercam-reveal.js: a reveal.js plugin for slides that embed Hypercam in an iframe.
 * Plain JavaScript, no build step, no dependencies; reveal.js 4 or later (tested with 6.0.2).
 *
 *   <script src="reveal/reveal.js"></script>
 *   <script src="hypercam-reveal.js"></script>
 *   <script>Reveal.initialize({ plugins: [HypercamReveal] });</script>
 *
 *   <section>
 *     <iframe data-hypercam src="../index.html#lesson=euler&model=euler&euler=30,-90,0&panel=none"
 *             width="800" height="450" title="Hypercam: Euler angles"></iframe>
 *     <span class="fragment" data-hypercam-state="lesson=euler&model=euler&euler=30,-45,0&panel=none"></span>
 *   </section>
 *
 * What it does:
 * - A fragment with data-hypercam-state="STATE" sets its slide's Hypercam iframe to STATE
 *   when it is shown, and back to the state of the previous such fragment (or the iframe's
 *   own state, the hash of its src or data-src) when it is hidden. The slide's Hypercam
 *   iframe is the one with the data-hypercam attribute, else its first iframe; a fragment may
 *   name another with data-hypercam-target="CSS selector".
 * - Arriving on a slide (either way) brings its iframe to the state of its fragments, unless
 *   that is already the state the plugin last gave it (what the audience dragged stays).
 * - An iframe that is still loading (or reloaded by reveal's lazy loading) gets its state
 *   when the app in it says it is ready: requests are queued until the app answers, and
 *   only the latest one is sent.
 * - It tells each Hypercam iframe the slide's scale (reveal scales slides with a CSS
 *   transform), so the app draws at the pixel size the iframe has on screen.
 * - Esc in an iframe gives the keyboard back to the deck. (The app forwards the deck's keys
 *   itself, through reveal's postMessage API, which must stay on: `postMessage: true`, the
 *   default. With it off, this plugin forwards them with Reveal.triggerKey.)
 *
 * The messages (JSON strings, as reveal's own): to the app {namespace: 'hypercam', method:
 * 'set' | 'state' | 'pixelRatio', args, id}; from it {namespace: 'hypercam', eventName:
 * 'ready' | 'statechanged' | 'callback' | 'key' | 'paused' | 'resumed', ...}. The plugin
 * re-dispatches each message from an app as a reveal event 'hypercam:EVENTNAME' with
 * {iframe, message}, e.g. Reveal.on('hypercam:statechanged', (e) => console.log(e.message.state)).
 * Its API: Reveal.getPlugin('hypercam').set(iframe, state), .state(iframe) (a Promise of the
 * report) and .views() (the iframes it drives).
 */
(function (root) {
  'use strict';

  /** The state in an iframe's URL (the hash of data-src or src), percent-decoded. */
  function initialState(iframe) {
    const url = iframe.getAttribute('data-src') || iframe.getAttribute('src') || '';
    const i = url.indexOf('#');
    const raw = i < 0 ? '' : url.slice(i + 1);
    try {
      return decodeURIComponent(raw);
    } catch (e) {
      return raw;
    }
  }

  function parse(data) {
    if (typeof data !== 'string' || data.charAt(0) !== '{') return null;
    try {
      const msg = JSON.parse(data);
      return msg && msg.namespace === 'hypercam' ? msg : null;
    } catch (e) {
      return null;
    }
  }

  function plugin() {
    let deck = null;
    /**
     * iframe → its view: { ready (its app answers), paused (its app has no WebGL context:
     * it answers set() with an error), initial, applied (the state last sent), wanted (to
     * send when ready), pending: Map(id → resolve), sets: Map(id → state) }
     */
    const views = new Map();
    let nextId = 1;

    function slideOf(el) {
      return el.closest('section');
    }

    /** The Hypercam iframe of a slide, or of a fragment (data-hypercam-target, else its slide's). */
    function iframeOf(el) {
      const target = el.getAttribute && el.getAttribute('data-hypercam-target');
      if (target) return document.querySelector(target);
      const slide = slideOf(el);
      if (!slide) return null;
      return slide.querySelector('iframe[data-hypercam]') || slide.querySelector('iframe');
    }

    function view(iframe) {
      let v = views.get(iframe);
      if (!v) {
        v = { ready: false, paused: false, initial: initialState(iframe), applied: null, wanted: null, pending: new Map(), sets: new Map() };
        v.applied = v.initial;
        views.set(iframe, v);
        // reveal's lazy loading (data-src) loads and unloads iframes: each load is a new app
        // that starts from the URL's state and has not said it is ready.
        iframe.addEventListener('load', () => {
          v.ready = false;
          v.paused = false;
          v.initial = initialState(iframe);
          v.applied = v.initial;
          syncSlide(slideOf(iframe));
          // If the app was ready before this load event, its 'ready' has gone by: it answers this.
          post(iframe, { method: 'state' });
        });
      }
      return v;
    }

    function post(iframe, message) {
      if (!iframe.contentWindow) return;
      iframe.contentWindow.postMessage(JSON.stringify(Object.assign({ namespace: 'hypercam' }, message)), '*');
    }

    /** Asks for `state` in `iframe`: now if its app is ready, else when it is. */
    function want(iframe, state) {
      const v = view(iframe);
      v.wanted = state;
      flush(iframe);
    }

    function flush(iframe) {
      const v = view(iframe);
      if (!v.ready || v.paused || v.wanted === null) return;
      const state = v.wanted;
      const id = 'set-' + nextId++;
      v.wanted = null;
      v.applied = state;
      v.sets.set(id, state);
      post(iframe, { method: 'set', args: [state], id });
    }

    /** The state a slide's fragments give `iframe`: the last visible one's, else its own. */
    function fragmentState(slide, iframe) {
      let state = view(iframe).initial;
      if (!slide || !deck) return state;
      const visible = Array.from(slide.querySelectorAll('.fragment.visible[data-hypercam-state]'))
        .filter((f) => iframeOf(f) === iframe);
      // Fragment order is reveal's data-fragment-index (which it writes on every fragment).
      visible.sort((a, b) => Number(a.getAttribute('data-fragment-index') || 0) - Number(b.getAttribute('data-fragment-index') || 0));
      if (visible.length) state = visible[visible.length - 1].getAttribute('data-hypercam-state');
      return state;
    }

    function hypercamIframes(slide) {
      if (!slide) return [];
      const iframes = new Set();
      for (const f of slide.querySelectorAll('[data-hypercam-state]')) {
        const iframe = iframeOf(f);
        if (iframe) iframes.add(iframe);
      }
      for (const iframe of slide.querySelectorAll('iframe[data-hypercam]')) iframes.add(iframe);
      return Array.from(iframes);
    }

    /** Brings a slide's iframes to the state of its fragments (unless they have it from us). */
    function syncSlide(slide) {
      if (!slide || !deck || slide !== deck.getCurrentSlide()) return;
      for (const iframe of hypercamIframes(slide)) {
        const v = view(iframe);
        const state = fragmentState(slide, iframe);
        if (state !== v.applied || v.wanted !== null) want(iframe, state);
      }
    }

    function onFragments(event) {
      const list = event.fragments || (event.fragment ? [event.fragment] : []);
      const touched = new Set();
      for (const f of list) {
        if (!f.hasAttribute('data-hypercam-state')) continue;
        const iframe = iframeOf(f);
        if (iframe) touched.add(iframe);
      }
      for (const iframe of touched) want(iframe, fragmentState(slideOf(iframe), iframe));
    }

    function sendScale(iframe) {
      if (!deck || typeof deck.getScale !== 'function') return;
      const scale = deck.getScale();
      if (scale > 0) post(iframe, { method: 'pixelRatio', args: [scale] });
    }

    function onMessage(event) {
      const msg = parse(event.data);
      if (!msg) return;
      let iframe = null;
      for (const candidate of document.querySelectorAll('iframe')) {
        if (candidate.contentWindow === event.source) {
          iframe = candidate;
          break;
        }
      }
      if (!iframe) return;
      const v = view(iframe);
      // A paused app (its WebGL context was taken) answers set() with an error: hold the
      // states back until it has resumed.
      if (msg.eventName === 'paused') v.paused = true;
      if (msg.eventName === 'resumed') v.paused = false;
      // Any message from the app means it is up and listening.
      if (!v.ready) {
        v.ready = true;
        sendScale(iframe);
        if (v.wanted === null) syncSlide(slideOf(iframe));
      }
      if (msg.eventName === 'callback' && msg.id !== undefined) {
        if (v.sets.has(msg.id)) {
          const state = v.sets.get(msg.id);
          v.sets.delete(msg.id);
          // Paused in between: ask again when it is back.
          if (msg.error && /paused/.test(msg.error) && v.wanted === null) v.wanted = state;
        }
        if (v.pending.has(msg.id)) {
          const resolve = v.pending.get(msg.id);
          v.pending.delete(msg.id);
          resolve(msg);
        }
      }
      if (msg.eventName === 'key') {
        if (msg.key === 'Escape' && document.activeElement === iframe) iframe.blur();
        if (deck && deck.getConfig().postMessage === false && typeof msg.keyCode === 'number') deck.triggerKey(msg.keyCode);
      }
      flush(iframe);
      if (deck) deck.dispatchEvent({ target: iframe, type: 'hypercam:' + msg.eventName, data: { iframe, message: msg } });
    }

    return {
      id: 'hypercam',
      init(reveal) {
        deck = reveal;
        window.addEventListener('message', onMessage);
        deck.on('fragmentshown', onFragments);
        deck.on('fragmenthidden', onFragments);
        deck.on('slidechanged', (e) => syncSlide(e.currentSlide));
        deck.on('ready', (e) => syncSlide(e.currentSlide));
        deck.on('resize', () => views.forEach((v, iframe) => v.ready && sendScale(iframe)));
        // Every Hypercam iframe of the deck is known from the start, so its 'ready' is heard.
        for (const f of deck.getSlidesElement().querySelectorAll('[data-hypercam-state]')) {
          const iframe = iframeOf(f);
          if (iframe) view(iframe);
        }
        for (const iframe of deck.getSlidesElement().querySelectorAll('iframe[data-hypercam]')) view(iframe);
      },
      /** Sets an iframe's state (queued until its app is ready). */
      set(iframe, state) {
        want(iframe, String(state));
      },
      /** A Promise of the report of an iframe's state (`window.hypercam.state()` in it). */
      state(iframe) {
        const v = view(iframe);
        const id = 'state-' + nextId++;
        return new Promise((resolve, reject) => {
          v.pending.set(id, (msg) => (msg.error ? reject(new Error(msg.error)) : resolve(msg.result)));
          post(iframe, { method: 'state', id });
        });
      },
      /** The iframes the plugin drives. */
      views() {
        return Array.from(views.keys());
      },
    };
  }

  root.HypercamReveal = plugin;
})(typeof window !== 'undefined' ? window : this);
