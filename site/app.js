// @ts-check
// The page around the wasm app: starts it on the canvas from the URL hash, keeps the hash
// and the state in step, shows a loading indicator, a panic's message, or an explanation
// with a pre-rendered picture when WebGL2 is missing, and offers `window.hypercam`:
//
//   hypercam.ready      Promise, resolves after the first frame has been drawn
//   hypercam.state()    the report (same JSON as `hypercam inspect`) of the state last drawn
//   hypercam.set(s)     Promise, resolves after the next frame has drawn state string s;
//                       rejects with the parse error (and leaves the state as it is), and
//                       while the view is paused (no WebGL context; nothing is queued)
//   hypercam.layout()   views, arcball and q's point, in CSS px of the page (null until known)
//   hypercam.notice()   the notice shown to the user ("" when none)
//   hypercam.numbers()  the numbers panel's rows of the last frame, [[label, text], ...]
//   hypercam.frames()   frames drawn so far (counting on across a restart of the renderer)
//   hypercam.canonical() the canonical state string of the last frame
//   hypercam.paused()   why the view is paused: null, 'lost' (the browser took the WebGL
//                       context) or 'offscreen' (an embed gave it back while out of view)
//   hypercam.firstFrameMs  ms from navigation start to the first frame (null before)
//   hypercam.wasmBytes()  the size of the wasm instance's memory (one per page), bytes
//   hypercam.testPanic() makes the app panic at its next frame (tests the panic display)
//   hypercam.png({width, height, scale})  Promise of the PNG (Uint8Array) of the state last
//                       drawn, 1920 x 1080 by default: the bytes `hypercam render` writes
//
// It also makes the app a good guest in a slide (README, "Hypercam in a slide deck"): it
// never takes the keyboard focus on its own, hands the deck's keys to the embedding page,
// answers the page's messages, ends drags whose release it cannot see, mirrors the lesson
// and the numbers for screen readers, and pauses (instead of going blank) when the browser
// takes its WebGL context away. It saves the picture (S), prints a handout (Ctrl+P) and
// shares the link as a QR code (L): picture.js, handout.js, share.js.
import init, { WebHandle } from './pkg/hypercam_web.js';
import { DEFAULT_SIZE, download, pictureName, pictureOptions } from './picture.js';
import { closeShare, onShareClose, openShare, shareOpen } from './share.js';
import { fillHandout, handoutShows } from './handout.js';
import { lessonName, shareStates, stateUrl } from './state-string.js';

const $ = (id) => document.getElementById(id);
/** The app's canvas; replaced by a fresh one when the renderer restarts after a lost context. */
let canvas = /** @type {HTMLCanvasElement} */ ($('hypercam-canvas'));
/** In an iframe (a slide): the keys of the deck and the messages go to the parent window. */
const embedded = window.parent !== window;

/** The state string in the URL hash. */
function hashState() {
  // As typed: the state parser percent-decodes the whole string itself, by the same rule as the
  // CLI's (decoding here too would decode a state twice: %2541 is not A).
  return location.hash.slice(1);
}

let handle = null;
let wasmMemory = null; // the wasm instance's memory (for wasmBytes())
let hasOnChange = false; // the app tells us of state changes (else the frame loop polls)
let stopped = false;
let resolveReady;
let rejectReady;
const ready = new Promise((ok, fail) => {
  resolveReady = ok;
  rejectReady = fail;
});
ready.catch(() => {}); // a page without WebGL2 rejects it; that is shown, not an uncaught error

/** Promises waiting for a frame count above a number: [{ after, resolve, reject }]. */
let frameWaiters = [];
/** set() calls not drawn yet. */
let pendingSets = 0;
/** Hash navigations by the user whose state is not drawn yet: the page writes no hash meanwhile. */
let userNavigations = 0;
/**
 * The user's latest hash was refused: it stays in the address bar as typed (to be fixed), and
 * the page writes no hash until the next navigation or a change the user makes in the app.
 */
let refusedHash = false;
/** Frames drawn by the renderers before the current one (they restart after a lost context). */
let framesBefore = 0;

/** Why the view is paused (null, 'lost', 'offscreen'), and the state it shows when it resumes. */
let paused = null;
let pausedState = '';
let resuming = false;

const parseJson = (text) => (text ? JSON.parse(text) : null);

/** The app's layout is relative to the canvas; the page's API gives page coordinates. */
function toPage(layout) {
  if (!layout) return layout;
  const { left, top } = canvas.getBoundingClientRect();
  const dx = left + window.scrollX;
  const dy = top + window.scrollY;
  if (dx === 0 && dy === 0) return layout;
  const pt = (p) => (Array.isArray(p) ? [p[0] + dx, p[1] + dy] : p);
  for (const v of [...Object.values(layout.views || {}), ...Object.values(layout.buttons || {})]) {
    v.x += dx;
    v.y += dy;
  }
  if (layout.arcball) layout.arcball.center = pt(layout.arcball.center);
  layout.q_point = pt(layout.q_point);
  return layout;
}
const needHandle = () => {
  if (!handle) throw new Error('hypercam has not started');
  return handle;
};
const pausedError = () => new Error(paused === 'offscreen'
  ? 'the view is paused while it is off-screen'
  : 'the view is paused: the browser took its WebGL context away (click the view to resume)');

const api = {
  ready,
  firstFrameMs: null,
  frames: () => framesBefore + (handle && !paused && !resuming ? handle.frames() : 0),
  state: () => parseJson(needHandle().state()),
  canonical: () => needHandle().canonical(),
  layout: () => toPage(parseJson(needHandle().layout())),
  numbers: () => parseJson(needHandle().numbers()),
  paused: () => paused,
  wasmBytes: () => (wasmMemory ? wasmMemory.buffer.byteLength : 0),
  testPanic: () => needHandle().test_panic(),
  png(options) {
    const h = needHandle();
    let args;
    try {
      args = pictureOptions(options);
    } catch (e) {
      return Promise.reject(e);
    }
    // After the current task: a 4K picture takes a moment, and the caller's code runs first.
    return new Promise((resolve, reject) => setTimeout(() => {
      try {
        resolve(h.png(args.width, args.height, args.scale));
      } catch (e) {
        reject(new Error(`png(): ${errorText(e)}`));
      }
    }, 0));
  },
  notice: () => jsNotice || (handle ? handle.notice() : ''),
  set(s) {
    const h = needHandle();
    if (paused || resuming) return Promise.reject(pausedError());
    // A new state asked for: the page's notice about an older one is out of date (a bad one
    // sets its own again below, where it is refused).
    if (jsNotice) showNotice('');
    const error = h.set(String(s));
    if (error !== undefined && error !== null) return Promise.reject(new Error(error));
    const after = api.frames();
    // Until it is drawn, a change of the state is this set()'s, not the user's (see canonicalChanged).
    pendingSets++;
    return new Promise((resolve, reject) =>
      frameWaiters.push({
        after,
        resolve: (report) => {
          pendingSets--;
          resolve(report);
        },
        reject: (e) => {
          pendingSets--;
          reject(e);
        },
      }),
    );
  },
};
window.hypercam = api;

// --- Focus: the app takes the keyboard only when the user gives it ---------------------
//
// eframe focuses its hidden text input when it starts (eframe 0.38, web/text_agent.rs,
// `TextAgent::attach`), and after every frame it paints it focuses the canvas again while
// the canvas or that input is the document's activeElement (web/app_runner.rs,
// `handle_platform_output`). In a slide that takes the deck's keys on load, and, since an
// iframe's activeElement stays the canvas after the user clicked into the deck, it pulls the
// keyboard back at the next repaint. Both are plain `element.focus()` calls (wasm-bindgen
// calls the method on the element), so this guard lets a focus() of the canvas or of
// eframe's input through only during a pointer press on the canvas, or while the app has
// the focus already (eframe moving it between the canvas and its input for a text field).
// Tab into the canvas is the browser's own focusing, not a focus() call: keyboard users
// still get in.

let pressing = false; // a pointer press on the canvas is being handled
const nativeFocus = HTMLElement.prototype.focus;

/**
 * The canvas or eframe's hidden text input (which it inserts right after the canvas).
 * @param {unknown} el
 * @returns {el is HTMLElement}
 */
const isAppElement = (el) => !!el && (el === canvas || (el instanceof HTMLInputElement && el.previousSibling === canvas));
const appHasFocus = () => document.hasFocus() && isAppElement(document.activeElement);

HTMLElement.prototype.focus = function focus(options) {
  if (isAppElement(this) && !pressing && !appHasFocus()) return undefined; // not taken, see above
  return nativeFocus.call(this, options);
};

// eframe's text input is focusable, and right after the canvas: Tab from the canvas would
// land on it and eframe would put the focus straight back on the canvas (a Tab trap). It is
// only ever focused by eframe itself, for a text field, so it leaves the tab order.
new MutationObserver((records) => {
  for (const record of records) {
    for (const node of record.addedNodes) {
      if (node !== canvas && isAppElement(node)) node.tabIndex = -1;
    }
  }
}).observe(document.body, { childList: true });

// The Share overlay was opened from the app (L or its button): closing it gives the app the
// keyboard back, which the guard above would refuse as a focus() the user did not ask for.
onShareClose((el) => nativeFocus.call(isAppElement(el) ? canvas : el));

/** Esc in a slide: the keyboard goes back to the deck. */
function giveFocusBack() {
  pressing = false;
  const active = /** @type {HTMLElement | null} */ (document.activeElement);
  if (active && active !== document.body && typeof active.blur === 'function') active.blur();
  try {
    window.parent.focus(); // allowed across origins (a WindowProxy's focus())
  } catch {
    // the plugin also moves the focus when it hears the Escape key message
  }
}

// --- Keys: the deck's go to the deck ------------------------------------------------------
//
// In a slide, the keys a deck navigates with go to the parent as reveal.js's own
// postMessage call `triggerKey(keyCode)`: reveal then does exactly what it does for that key
// in the deck (next/prev with its fragments, its navigationMode and rtl, the overview on
// Esc/O, pause on B and period, fullscreen on F, the deck's own key bindings). Every
// forwarded key is also posted as {namespace: 'hypercam', eventName: 'key', key, code,
// keyCode} for other deck tools. Only unmodified keys go: Shift+arrows and the app's own
// keys stay in the app, and nothing typed into a text field (eframe's input while an egui
// text field is edited) is forwarded. Tab always goes to the browser (eframe would
// preventDefault it to move its own focus), so it leaves the canvas.

/** reveal.js's key codes (js/controllers/keyboard.js) of the keys forwarded to the deck. */
const DECK_KEY_CODES = new Set([
  37, 38, 39, 40, // ArrowLeft, ArrowUp, ArrowRight, ArrowDown
  33, 34, // PageUp, PageDown
  32, 36, 35, // Space, Home, End
  78, 80, // N, P
  27, 79, // Esc, O: the overview
  70, // F: fullscreen
  66, 190, // B, period: pause (black screen)
]);

const isTextEntry = (el) => !!el && (el.isContentEditable || el instanceof HTMLTextAreaElement || el instanceof HTMLSelectElement
  || (el instanceof HTMLInputElement && !['button', 'checkbox', 'radio', 'range', 'submit', 'reset'].includes(el.type)));
const isDeckKey = (e) => embedded && DECK_KEY_CODES.has(e.keyCode) && !e.shiftKey && !e.ctrlKey && !e.altKey && !e.metaKey
  && !e.isComposing && !isTextEntry(e.target);

window.addEventListener('keydown', (e) => {
  if (e.key === 'Tab') {
    e.stopImmediatePropagation(); // not to eframe: the browser moves the focus on
    return;
  }
  if (shareOpen()) {
    // The overlay has the keyboard: Esc closes it (it does not go to the deck), the rest is
    // the overlay's buttons' and fields'.
    e.stopImmediatePropagation();
    if (e.key === 'Escape') {
      e.preventDefault();
      closeShare();
    }
    return;
  }
  // Ctrl+P and Ctrl+S are the browser's (eframe would swallow them: it prevents their default
  // for apps that take them): Ctrl+P prints the handout once its picture is ready, Ctrl+S
  // saves the page (the single offline file saves itself whole).
  const browserKey = (e.ctrlKey || e.metaKey) && !e.altKey && !e.shiftKey;
  if (browserKey && (e.key === 's' || e.key === 'S')) {
    e.stopImmediatePropagation();
    return;
  }
  if (browserKey && (e.key === 'p' || e.key === 'P') && handle && api.firstFrameMs !== null) {
    e.stopImmediatePropagation();
    e.preventDefault();
    printHandout();
    return;
  }
  if (!isDeckKey(e)) return;
  e.preventDefault();
  e.stopImmediatePropagation();
  postToParent({ method: 'triggerKey', args: [e.keyCode] });
  postToParent({ namespace: 'hypercam', eventName: 'key', key: e.key, code: e.code, keyCode: e.keyCode });
  if (e.keyCode === 27) giveFocusBack();
}, true);
window.addEventListener('keyup', (e) => {
  if (e.key === 'Tab' || isDeckKey(e) || shareOpen()) e.stopImmediatePropagation();
}, true);

// --- Drags end cleanly ---------------------------------------------------------------------
//
// eframe ends a drag at a `pointerup` on the document (web/events.rs). In an iframe a release
// outside the frame may never arrive there, and egui goes on believing the button is down:
// the camera would turn on mere hovering. So a drag also ends at a mouse move with no button
// held, a blur of the window, or the page being hidden: a synthetic `pointerup` at the last
// position goes to eframe's document listener, which releases the button in egui.

const held = new Set(); // buttons pressed on the canvas and not released yet
let lastPointer = { clientX: 0, clientY: 0, pointerId: 1 };

function endDrag() {
  if (held.size === 0) return;
  const buttons = [...held];
  held.clear();
  pressing = false; // the release was not on the canvas: it gives no focus
  for (const button of buttons) {
    document.dispatchEvent(new PointerEvent('pointerup', {
      bubbles: true,
      cancelable: true,
      clientX: lastPointer.clientX,
      clientY: lastPointer.clientY,
      pointerId: lastPointer.pointerId,
      pointerType: 'mouse',
      isPrimary: true,
      button,
      buttons: 0,
    }));
  }
}

window.addEventListener('pointerdown', (e) => {
  lastPointer = e;
  if (e.target !== canvas) return;
  pressing = true;
  if (e.pointerType !== 'touch') held.add(e.button);
}, true);
window.addEventListener('pointermove', (e) => {
  // Released elsewhere: the drag ends where it was last seen (where it left the iframe), not
  // where the pointer comes back.
  if (held.size > 0 && e.pointerType !== 'touch' && e.buttons === 0) endDrag();
  lastPointer = e;
}, true);
for (const type of /** @type {const} */ (['pointerup', 'pointercancel'])) {
  window.addEventListener(type, (e) => {
    lastPointer = e;
    held.delete(e.button);
    // After eframe's own listeners (which focus the canvas for a touch) have run.
    setTimeout(() => { pressing = false; }, 0);
  }, true);
}
window.addEventListener('blur', () => {
  endDrag();
  pressing = false;
});
window.addEventListener('pagehide', endDrag);
document.addEventListener('visibilitychange', () => {
  if (document.hidden) endDrag();
});

// --- What the page shows instead of the canvas ----------------------------------------

function hideLoading() {
  $('loading').hidden = true;
}

function showPanic(message) {
  if (stopped) return;
  stopped = true;
  hideLoading();
  $('paused').hidden = true;
  $('panic-message').textContent = message || 'unknown error';
  $('panic').hidden = false;
  canvas.hidden = true;
  const error = new Error(`hypercam panicked: ${message}`);
  rejectReady(error);
  for (const w of frameWaiters.splice(0)) w.reject(error);
}

function showNoWebGL(reason) {
  if (stopped) return;
  stopped = true;
  hideLoading();
  canvas.hidden = true;
  if (reason) $('nowebgl-reason').append(` (${reason})`);
  const state = hashState();
  $('nowebgl-state').textContent = state === '' ? "'' (the default state)" : `'${state}'`;
  const img = /** @type {HTMLImageElement} */ ($('fallback'));
  img.src = img.dataset.src; // loaded only when shown
  $('nowebgl').hidden = false;
  rejectReady(new Error(`WebGL2 is not available${reason ? ': ' + reason : ''}`));
}

/**
 * The page's own notice (a bad hash after start, which the app never saw, or a bad state
 * from the embedding page), shown over the canvas until the state changes; the app shows
 * its own notices in its panel.
 */
let jsNotice = '';
let shownNotice = null;
function updateNotice() {
  // The page's own notice, else the app's when its panel (where the app shows it) is not open:
  // an embed with panel=none or a closed panel still says what was wrong with its state.
  const appNotice = handle && !paused && !resuming ? handle.notice() : '';
  const text = jsNotice || (appNotice && panelMode() !== 'open' ? appNotice : '');
  if (text === shownNotice) return;
  shownNotice = text;
  $('notice').textContent = text;
  $('notice').hidden = text === '';
}
function showNotice(text) {
  jsNotice = text;
  updateNotice();
}

/** Is the canvas's WebGL context lost? (Only asked of a canvas eframe made a context on.) */
function contextLost(c) {
  try {
    const gl = c.getContext('webgl2');
    return !!gl && gl.isContextLost();
  } catch {
    return false;
  }
}

/** Turns a panic into the page's message; true when it did. */
function checkPanic() {
  if (handle && !stopped && !paused && handle.has_panicked()) {
    // A renderer that died because its context went away is a paused view, not a crash.
    if (contextLost(canvas)) {
      pause('lost', { panicked: true });
      return true;
    }
    showPanic(handle.panic_message() || 'the app panicked');
    return true;
  }
  return stopped;
}

// --- The embedding page: messages -------------------------------------------------------
//
// In an iframe the page talks with its parent in JSON strings, like reveal.js does:
//   to the app:   {namespace: 'hypercam', method: 'set', args: [STATE]}   sets the state
//                 {namespace: 'hypercam', method: 'state'}                asks for the report
//                 {namespace: 'hypercam', method: 'pixelRatio', args: [n]} the slide's scale
//   from the app: {namespace: 'hypercam', eventName: 'ready', state}      after the first frame
//                 {namespace: 'hypercam', eventName: 'statechanged', state} (with the URL hash)
//                 {namespace: 'hypercam', eventName: 'callback', method, result | error}
//                 {namespace: 'hypercam', eventName: 'key', key, code, keyCode}
//                 {namespace: 'hypercam', eventName: 'paused' | 'resumed', reason}
// A request's `id`, if any, comes back in its callback. Anything else is ignored. None of
// the app's messages has a `method` that is a reveal.js API name, so a deck's reveal (which
// calls any method it is sent) leaves them alone.

function postToParent(message) {
  if (embedded) window.parent.postMessage(JSON.stringify(message), '*');
}

/** A hypercam request from a message's data, or null (not JSON, not ours). */
function parseRequest(data) {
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

function answer(request, body) {
  const reply = { namespace: 'hypercam', eventName: 'callback', method: request.method, ...body };
  if (request.id !== undefined) reply.id = request.id;
  postToParent(reply);
}

const errorText = (e) => String(e && e.message ? e.message : e);

async function onRequest(request) {
  const args = Array.isArray(request.args) ? request.args : [];
  try {
    if (request.method === 'set') {
      if (typeof args[0] !== 'string') throw new Error('set takes one state string: {method: "set", args: [STATE]}');
      await ready;
      try {
        await api.set(args[0]);
      } catch (e) {
        if (!paused && !resuming) showNotice(`The slide asked for a bad state (${errorText(e)}); showing the previous state instead.`);
        throw e;
      }
      answer(request, { result: api.canonical() });
    } else if (request.method === 'state') {
      await ready;
      answer(request, { result: api.state() });
    } else if (request.method === 'pixelRatio') {
      const n = Number(args[0]);
      if (!(n > 0 && n <= 8)) throw new Error('pixelRatio takes one number in (0, 8]');
      setSlideScale(n);
      answer(request, { result: effectivePixelRatio() });
    } else {
      throw new Error(`unknown method "${request.method}" (set, state, pixelRatio)`);
    }
  } catch (e) {
    answer(request, { error: errorText(e) });
  }
}

window.addEventListener('message', (e) => {
  if (!embedded || e.source !== window.parent) return;
  const request = parseRequest(e.data);
  if (request) onRequest(request);
});

// --- The URL hash <-> the state ---------------------------------------------------------

let lastCanonical = null; // the canonical state the hash was last brought in step with
let postedCanonical = null; // the state the parent was last told of
let hashTimer = null;
let lastHashWrite = -Infinity;
let unwrittenSince = null; // when the oldest change the hash does not show yet was made
let hashDue = 0; // when the pending write (hashTimer) is due
// A change reaches the URL at once if the hash was last written HASH_REST_MS ago or more (a
// click), else when the state has rested HASH_REST_MS, and at the latest HASH_MAX_WAIT_MS after
// the change (a drag, Play): about 30 writes in 30 s of dragging. Safari refuses more than 100
// history writes in 30 s (a SecurityError), Chromium more than 200 in 10 s, and each write costs
// the page about a millisecond, on the frame it falls on.
const HASH_REST_MS = 250;
const HASH_MAX_WAIT_MS = 1000;

function writeHash() {
  hashTimer = null;
  unwrittenSince = null;
  // A user's navigation is on its way, or was refused and stays as typed: writing the state
  // now would undo it.
  if (userNavigations > 0 || refusedHash) return;
  lastHashWrite = performance.now();
  const target = stateUrl(lastCanonical);
  try {
    if (target !== location.href) history.replaceState(history.state, '', target);
  } catch {
    // Over the browser's limit of writes: the state is still the app's, the URL catches up.
    hashDue = lastHashWrite + HASH_MAX_WAIT_MS;
    hashTimer = setTimeout(writeHash, HASH_MAX_WAIT_MS);
  }
  // Not before 'ready' (which carries the state): the deck hears of a change only after it.
  if (api.firstFrameMs !== null && lastCanonical !== postedCanonical) {
    postedCanonical = lastCanonical;
    postToParent({ namespace: 'hypercam', eventName: 'statechanged', state: lastCanonical });
  }
  updateOpenLink();
}

/** The state changed (by the user, a hash change or set()): mirror it in the hash, throttled. */
function canonicalChanged(canonical) {
  lastCanonical = canonical;
  // A change the user made in the app (a drag, a control) makes the page's notice old news; a
  // change by a set() still on its way does not (a good hash then a bad one in one frame: the
  // notice is the bad one's).
  if (pendingSets === 0) {
    jsNotice = '';
    refusedHash = false;
  }
  scheduleHashWrite();
}

function scheduleHashWrite() {
  const now = performance.now();
  // A write already due goes ahead (it writes the latest state): a change right after a click
  // must not hold the click's write back.
  if (hashTimer !== null && hashDue <= now) return;
  if (unwrittenSince === null) {
    unwrittenSince = now;
    hashDue = now - lastHashWrite >= HASH_REST_MS ? now : now + HASH_REST_MS;
  } else {
    hashDue = Math.min(now + HASH_REST_MS, unwrittenSince + HASH_MAX_WAIT_MS);
  }
  cancelHashWrite();
  hashTimer = setTimeout(writeHash, Math.max(0, hashDue - now));
}

function cancelHashWrite() {
  if (hashTimer !== null) clearTimeout(hashTimer);
  hashTimer = null;
}

/** The state string of a URL's hash, as typed (the hash a hashchange went to). */
function hashOfUrl(url) {
  const i = String(url).indexOf('#');
  return i < 0 ? '' : String(url).slice(i + 1);
}

window.addEventListener('hashchange', (event) => {
  if (!handle || stopped) return;
  // Where the user went (location.hash may already hold a later write of the page's).
  const s = hashOfUrl(event.newURL);
  // A new navigation: the notice of an older one is out of date, also when it goes back to
  // the state on screen.
  showNotice('');
  refusedHash = false;
  if (s === lastCanonical) return;
  if (paused) {
    pausedState = s; // the URL is the state: shown when the view resumes
    return;
  }
  // The user's navigation wins over the page's pending write of an older state (during Play
  // the state changes every frame).
  cancelHashWrite();
  unwrittenSince = null;
  userNavigations++;
  api
    .set(s)
    .catch((e) => {
      refusedHash = true;
      showNotice(`Bad state in the URL (${e.message}); showing the previous state instead.`);
    })
    .finally(() => {
      userNavigations--;
      // Bring the hash to the canonical form of what is drawn (writeHash leaves a refused one as typed).
      if (userNavigations === 0 && lastCanonical !== hashState()) scheduleHashWrite();
    });
});

// --- "Open in Hypercam ↗" when the panel is hidden --------------------------------------

/** The app's resolved panel mode (layout().panel), or the state's panel= key without it. */
function panelMode() {
  let layout = null;
  try {
    layout = parseJson(handle.layout());
  } catch {
    layout = null;
  }
  if (layout && typeof layout.panel === 'string') return layout.panel;
  return /(?:^|&)panel=none(?:&|$)/.test(lastCanonical || '') ? 'none' : 'open';
}

function updateOpenLink() {
  const link = /** @type {HTMLAnchorElement} */ ($('open-full'));
  if (!handle || lastCanonical === null) return;
  const show = panelMode() === 'none';
  if (show) {
    const href = stateUrl(shareStates(lastCanonical).full);
    if (link.href !== href) link.href = href;
  }
  if (link.hidden === show) link.hidden = !show;
}

// --- The screen-reader mirror -------------------------------------------------------------

const MIRROR_INTERVAL_MS = 500;
let lessonTexts = null; // name → {title, text}, from the app's registry
let lastMirror = 0;
let mirroredNumbers = null;
let mirroredLesson;

function loadLessonTexts() {
  lessonTexts = new Map();
  try {
    if (typeof handle.lessons === 'function') {
      for (const l of JSON.parse(handle.lessons())) lessonTexts.set(l.name, l);
    }
  } catch {
    // no texts: the mirror then has the numbers only
  }
}

/** The registry's entry ({name, title, text, …}) of a canonical state's lesson; null for none. */
function lessonOf(canonical) {
  if (lessonTexts === null) loadLessonTexts();
  const name = lessonName(canonical);
  return (name && lessonTexts.get(name)) || null;
}

/** The title of the free camera (no lesson), for the mirror and the handout. */
const FREE_CAMERA_TITLE = 'Hypercam: the camera and its orientation on the hypersphere';

/** Sets a node's text only when it changed, so a live region announces only what changed. */
function setText(node, text) {
  if (node.textContent !== text) node.textContent = text;
}

function updateMirror(now) {
  if (now - lastMirror < MIRROR_INTERVAL_MS || !handle || paused || resuming) return;
  lastMirror = now;
  const canonical = handle.canonical();
  const lesson = lessonName(canonical);
  if (lesson !== mirroredLesson) {
    mirroredLesson = lesson;
    const info = lessonOf(canonical);
    setText($('sr-title'), info ? `Hypercam lesson: ${info.title}` : FREE_CAMERA_TITLE);
    setText($('sr-text'), info ? info.text : '');
  }
  const numbers = handle.numbers();
  if (numbers === mirroredNumbers) return;
  mirroredNumbers = numbers;
  let rows;
  try {
    rows = JSON.parse(numbers) || [];
  } catch {
    return;
  }
  const list = $('sr-numbers');
  while (list.children.length > rows.length * 2) list.lastElementChild.remove();
  rows.forEach(([label, text], i) => {
    let dt = list.children[2 * i];
    let dd = list.children[2 * i + 1];
    if (!dt) {
      dt = list.appendChild(document.createElement('dt'));
      dd = list.appendChild(document.createElement('dd'));
    }
    setText(dt, String(label));
    setText(dd, String(text));
  });
}

// --- What the app asks the page to do: save the picture, share, print -------------------


function savePicture() {
  const canonical = handle.canonical();
  api.png().then((bytes) => download(bytes, pictureName(canonical)), (e) => showNotice(`The picture could not be saved (${errorText(e)}).`));
}

/** The handout of the state last drawn; resolves once its picture is decoded. */
function prepareHandout() {
  const canonical = handle.canonical();
  const info = lessonOf(canonical);
  const title = info ? `Hypercam: ${info.title}` : FREE_CAMERA_TITLE;
  const png = handle.png(DEFAULT_SIZE.width, DEFAULT_SIZE.height, undefined);
  return fillHandout({ canonical, link: stateUrl(shareStates(canonical).full), png, title, text: info ? info.text : '', numbers: parseJson(handle.numbers()) || [] });
}

async function printHandout() {
  try {
    await prepareHandout();
  } catch (e) {
    showNotice(`The handout's picture could not be made (${errorText(e)}); printing without it.`);
  }
  window.print();
}

// The browser's own Print (its menu): the handout is filled now if it is out of date (its
// picture may then still be decoding: Ctrl+P, which waits for it, is the sure way).
window.addEventListener('beforeprint', () => {
  if (!handle || api.firstFrameMs === null || paused || handoutShows(handle.canonical())) return;
  try {
    prepareHandout();
  } catch {
    // printed without the picture
  }
});

function pageAction(name) {
  if (!handle || stopped) return;
  if (name === 'save-picture') savePicture();
  else if (name === 'share') openShare(handle.canonical(), (text) => handle.qr(text));
}

// --- prefers-reduced-motion ------------------------------------------------------------------

const reducedMotion = typeof window.matchMedia === 'function' ? window.matchMedia('(prefers-reduced-motion: reduce)') : null;
function applyReducedMotion() {
  if (handle && typeof handle.set_reduced_motion === 'function') handle.set_reduced_motion(!!(reducedMotion && reducedMotion.matches));
}
if (reducedMotion) reducedMotion.addEventListener('change', applyReducedMotion);

// --- Crisp when scaled: the slide's scale --------------------------------------------------
//
// reveal.js scales a slide with a CSS transform (`translate(-50%, -50%) scale(s)` on its
// .slides), which the iframe's document cannot see: eframe sizes the canvas's backing store
// from the ResizeObserver's device-pixel-content-box (the layout size times devicePixelRatio,
// before transforms), so at s = 2 the picture is drawn at half the pixels it covers and
// blurred up. The plugin tells the app s ({method: 'pixelRatio', args: [s]}); the app then
// lays the canvas out s times larger and scales it back down by the same transform (the
// backing store gets the on-screen pixel count), and reports devicePixelRatio × s to eframe,
// so egui's points stay the iframe's CSS pixels (pointer positions come from the canvas's
// on-screen rectangle, unchanged) while it draws with s times the pixels per point.

const dprDescriptor = Object.getOwnPropertyDescriptor(window, 'devicePixelRatio')
  || Object.getOwnPropertyDescriptor(Window.prototype, 'devicePixelRatio');
const nativePixelRatio = () => {
  const r = dprDescriptor && dprDescriptor.get ? dprDescriptor.get.call(window) : 1;
  return r > 0 && Number.isFinite(r) ? r : 1;
};
let slideScale = 1;
/** The slide's scale the deck asked for (1 when not on a scaled slide). */
let requestedScale = 1;
/** The GPU's largest texture side (read in hasWebGL2): a larger canvas cannot be presented. */
let maxBackingSide = 8192;
const effectivePixelRatio = () => nativePixelRatio() * slideScale;
if (dprDescriptor && dprDescriptor.get && dprDescriptor.configurable) {
  Object.defineProperty(window, 'devicePixelRatio', { configurable: true, enumerable: true, get: effectivePixelRatio });
}

function applySlideScale(c) {
  const s = slideScale;
  c.style.width = s === 1 ? '' : `${100 * s}%`;
  c.style.height = s === 1 ? '' : `${100 * s}%`;
  c.style.transform = s === 1 ? '' : `scale(${1 / s})`;
  c.style.transformOrigin = s === 1 ? '' : '0 0';
}

function setSlideScale(n) {
  requestedScale = n;
  fitBackingStore();
}

/**
 * The backing store's scale: the deck's, but not below 1 (a slide shown smaller than its
 * iframe, the overview, is drawn at the iframe's own size) and never beyond the largest
 * texture the GPU presents. A window wider than that (8193 px here) gets a scale below 1: the
 * picture is drawn at the largest size the GPU can present and stretched the last bit, where
 * eframe's surface would otherwise fail to configure and the app panic. Rounded down to a
 * hundredth, so the backing store never rounds up past the limit.
 */
function fitBackingStore() {
  const side = Math.max(window.innerWidth, window.innerHeight, 1) * nativePixelRatio();
  const s = Math.floor(Math.min(Math.max(requestedScale, 1), maxBackingSide / side) * 100) / 100;
  if (s === slideScale || !(s > 0)) return;
  slideScale = s;
  applySlideScale(canvas);
}
window.addEventListener('resize', fitBackingStore);

// --- A lost WebGL context: pause, keep the state, resume on a click --------------------------
//
// Chromium keeps about 16 WebGL contexts per renderer process and takes the oldest away from
// the 17th on ("Too many active WebGL contexts"); a GPU reset does the same. eframe has no
// way back from that, so the page stops its renderer, says so over the canvas, and on a
// click (or when the browser restores the context) starts a new renderer on a fresh canvas
// with the last state.

function pause(reason, { panicked = false } = {}) {
  if (paused || stopped) return;
  paused = reason;
  pausedState = lastCanonical !== null ? lastCanonical : hashState();
  endDrag();
  const h = handle;
  if (!panicked) framesBefore += h.frames();
  try {
    h.destroy(); // no more frames on a dead context
  } catch {
    // a renderer that panicked may not come apart cleanly; it is dropped anyway
  }
  if (reason === 'offscreen') {
    // Give the context back now rather than at garbage collection, so the slot is free.
    try {
      const gl = canvas.getContext('webgl2');
      const ext = gl && gl.getExtension('WEBGL_lose_context');
      if (ext && !gl.isContextLost()) ext.loseContext();
    } catch {
      // nothing to give back
    }
  }
  hideLoading();
  $('paused-message').textContent = reason === 'offscreen'
    ? 'Paused while off-screen; click to resume'
    : 'This view was paused by the browser; click to resume';
  $('paused').hidden = false;
  $('open-full').hidden = true;
  const error = pausedError();
  for (const w of frameWaiters.splice(0)) w.reject(error);
  postToParent({ namespace: 'hypercam', eventName: 'paused', reason, state: pausedState });
}

async function resume() {
  if (!paused || resuming || stopped) return;
  resuming = true;
  $('paused-message').textContent = 'Resuming…';
  const fresh = /** @type {HTMLCanvasElement} */ (canvas.cloneNode(false)); // same id, label and attributes, no context
  fresh.removeAttribute('width');
  fresh.removeAttribute('height');
  canvas.replaceWith(fresh);
  canvas = fresh;
  applySlideScale(canvas);
  const old = handle;
  try {
    old.free(); // the stopped renderer's memory (wasm-bindgen's destructor)
  } catch {
    // freed already, or a renderer that panicked: left to the garbage collector
  }
  try {
    await startRenderer(pausedState);
  } catch (e) {
    resuming = false;
    $('paused-message').textContent = `The view could not resume (${errorText(e)}); click to try again`;
    return;
  }
  // The first frame of the new renderer ends the pause (see the frame loop).
}

function resumed() {
  resuming = false;
  const reason = paused;
  paused = null;
  $('paused').hidden = true;
  updateOpenLink();
  postToParent({ namespace: 'hypercam', eventName: 'resumed', reason, state: handle.canonical() });
}

$('paused').addEventListener('click', () => resume());

function watchContext(c) {
  c.addEventListener('webglcontextlost', (e) => {
    e.preventDefault(); // asks the browser for webglcontextrestored when it can
    if (c === canvas && !resuming) pause('lost');
  });
  c.addEventListener('webglcontextrestored', () => {
    if (c === canvas && paused === 'lost') resume();
  });
}

// --- Off-screen embeds give their context back ------------------------------------------------
//
// In a slide, a view that has been out of the top-level viewport for a while (reveal hides
// slides far from the current one with display: none and moves the others off-screen)
// releases its WebGL context, so a deck with many views stays under the browser's limit;
// when it is in view again, it resumes by itself (~0.1-0.3 s), as does a view whose context
// the browser took while it was out of view. ?offscreen-release=MS sets the delay (0 never).

const OFFSCREEN_RELEASE_MS = (() => {
  const v = Number(new URLSearchParams(location.search).get('offscreen-release'));
  return new URLSearchParams(location.search).has('offscreen-release') && v >= 0 ? v : 30_000;
})();
let onScreen = true;
let offscreenTimer = null;

function onVisibility(visible) {
  const was = onScreen;
  onScreen = visible;
  clearTimeout(offscreenTimer);
  offscreenTimer = null;
  if (visible) {
    if (!was && paused) resume();
    return;
  }
  if (OFFSCREEN_RELEASE_MS > 0) {
    offscreenTimer = setTimeout(() => {
      if (!onScreen && !paused && !resuming && api.firstFrameMs !== null) pause('offscreen');
    }, OFFSCREEN_RELEASE_MS);
  }
}

if (embedded && typeof IntersectionObserver === 'function') {
  // The root element, not the canvas: the canvas is replaced when the renderer restarts.
  new IntersectionObserver((entries) => onVisibility(entries[entries.length - 1].isIntersecting))
    .observe(document.documentElement);
}

// --- The frame loop: first frame, waiters, state changes, notices ---------------------

let seenFrames = 0;
function onAnimationFrame(now) {
  if (stopped) return;
  requestAnimationFrame(onAnimationFrame);
  if (checkPanic() || paused && !resuming) return;
  if (resuming) {
    if (handle.frames() === 0) return;
    resumed();
  }
  const frames = api.frames();
  if (frames !== seenFrames) {
    seenFrames = frames;
    if (frames > 0 && api.firstFrameMs === null) {
      api.firstFrameMs = performance.now();
      performance.mark('hypercam:first-frame');
      if (lastCanonical === null) lastCanonical = handle.canonical();
      postedCanonical = lastCanonical;
      hideLoading();
      resolveReady();
      updateOpenLink();
      postToParent({ namespace: 'hypercam', eventName: 'ready', state: lastCanonical });
    }
    if (frameWaiters.length) {
      const due = frameWaiters.filter((w) => frames > w.after);
      frameWaiters = frameWaiters.filter((w) => frames <= w.after);
      // Each with what was drawn: the report of the frame's state.
      const report = due.length ? api.state() : null;
      for (const w of due) w.resolve(report);
    }
    if (!hasOnChange) {
      const canonical = handle.canonical();
      if (lastCanonical !== null && canonical !== lastCanonical) canonicalChanged(canonical);
    }
    updateNotice();
  }
  updateMirror(now);
}

// --- Start ------------------------------------------------------------------------------

/** Can this browser make a WebGL2 context? (The test context is given back at once.) */
function hasWebGL2() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return false;
    const side = gl.getParameter(gl.MAX_TEXTURE_SIZE);
    if (side > 0) maxBackingSide = Math.min(side, 16384);
    const ext = gl.getExtension('WEBGL_lose_context');
    if (ext) ext.loseContext(); // one fewer live context towards the browser's limit
    return true;
  } catch {
    return false;
  }
}

/** A new renderer (WebHandle) on the current canvas, from state string `initial`. */
async function startRenderer(initial) {
  handle = new WebHandle();
  hasOnChange = typeof handle.on_change === 'function';
  if (hasOnChange) {
    // Called from inside the app's frame: only note the string here, touch no handle method.
    handle.on_change((canonical) => canonicalChanged(canonical));
  }
  if (typeof handle.on_action === 'function') {
    // Called from inside the app's frame: the action runs after it.
    handle.on_action((name) => setTimeout(() => pageAction(name), 0));
  }
  applyReducedMotion();
  watchContext(canvas);
  fitBackingStore();
  await handle.start(canvas, initial);
}

window.addEventListener('error', () => setTimeout(checkPanic, 0));
window.addEventListener('unhandledrejection', () => setTimeout(checkPanic, 0));

async function main() {
  if (!hasWebGL2()) return showNoWebGL("getContext('webgl2') returned null");
  try {
    wasmMemory = (await init()).memory;
    // The phases of the start, for `npm run bench:web` (and the browser's performance panel).
    performance.mark('hypercam:wasm-ready');
  } catch (e) {
    return showPanic(`The app could not be loaded: ${errorText(e)}`);
  }
  try {
    await startRenderer(hashState());
    performance.mark('hypercam:started');
  } catch (e) {
    if (checkPanic()) return;
    const message = errorText(e);
    if (/webgl|getcontext|adapter|context/i.test(message)) return showNoWebGL(message);
    return showPanic(`The app could not start: ${message}`);
  }
  const poll = setInterval(() => {
    if (checkPanic() && stopped) clearInterval(poll);
  }, 250);
  requestAnimationFrame(onAnimationFrame);
}

main();
