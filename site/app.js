// The page around the wasm app: starts it on the canvas from the URL hash, keeps the hash
// and the state in step, shows a loading indicator, a panic's message, or an explanation
// with a pre-rendered picture when WebGL2 is missing, and offers `window.hypercam`:
//
//   hypercam.ready      Promise, resolves after the first frame has been drawn
//   hypercam.state()    the report (same JSON as `hypercam inspect`) of the state last drawn
//   hypercam.set(s)     Promise, resolves after the next frame has drawn state string s;
//                       rejects with the parse error (and leaves the state as it is)
//   hypercam.layout()   views, arcball and q's point, in CSS px of the page (null until known)
//   hypercam.notice()   the notice shown to the user ("" when none)
//   hypercam.numbers()  the numbers panel's rows of the last frame, [[label, text], ...]
//   hypercam.frames()   frames drawn so far
//   hypercam.canonical() the canonical state string of the last frame
//   hypercam.firstFrameMs  ms from navigation start to the first frame (null before)
//   hypercam.testPanic() makes the app panic at its next frame (tests the panic display)
import init, { WebHandle } from './pkg/hypercam_web.js';

const $ = (id) => document.getElementById(id);
const canvas = $('hypercam-canvas');

/** The state string in the URL hash (percent-decoded when that is valid). */
function hashState() {
  const raw = location.hash.slice(1);
  try {
    return decodeURIComponent(raw);
  } catch {
    return raw;
  }
}

let handle = null;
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

const api = {
  ready,
  firstFrameMs: null,
  frames: () => (handle ? handle.frames() : 0),
  state: () => parseJson(needHandle().state()),
  canonical: () => needHandle().canonical(),
  layout: () => toPage(parseJson(needHandle().layout())),
  numbers: () => parseJson(needHandle().numbers()),
  testPanic: () => needHandle().test_panic(),
  notice: () => jsNotice || (handle ? handle.notice() : ''),
  set(s) {
    const h = needHandle();
    const error = h.set(String(s));
    if (error !== undefined && error !== null) return Promise.reject(new Error(error));
    const after = h.frames();
    return new Promise((resolve, reject) => frameWaiters.push({ after, resolve, reject }));
  },
};
window.hypercam = api;

// --- What the page shows instead of the canvas ----------------------------------------

function hideLoading() {
  $('loading').hidden = true;
}

function showPanic(message) {
  if (stopped) return;
  stopped = true;
  hideLoading();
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
  const img = $('fallback');
  img.src = img.dataset.src; // loaded only when shown
  $('nowebgl').hidden = false;
  rejectReady(new Error(`WebGL2 is not available${reason ? ': ' + reason : ''}`));
}

/**
 * The page's own notice (a bad hash after start, which the app never saw), shown over the
 * canvas until the state changes; the app shows its own notices in its panel.
 */
let jsNotice = '';
let shownNotice = null;
function updateNotice() {
  const text = jsNotice;
  if (text === shownNotice) return;
  shownNotice = text;
  $('notice').textContent = text;
  $('notice').hidden = text === '';
}

/** Turns a panic into the page's message; true when it did. */
function checkPanic() {
  if (handle && !stopped && handle.has_panicked()) {
    showPanic(handle.panic_message() || 'the app panicked');
    return true;
  }
  return stopped;
}

// --- The URL hash <-> the state ---------------------------------------------------------

let lastCanonical = null; // the canonical state the hash was last brought in step with
let hashTimer = null;
let lastHashWrite = 0;
const HASH_INTERVAL_MS = 250; // browsers throttle replaceState; a drag writes a few times a second

function writeHash() {
  hashTimer = null;
  lastHashWrite = performance.now();
  const base = location.pathname + location.search;
  const target = lastCanonical === '' ? base : base + '#' + encodeURI(lastCanonical);
  if (target !== base + location.hash) history.replaceState(history.state, '', target);
}

/** The state changed (by the user, a hash change or set()): mirror it in the hash, throttled. */
function canonicalChanged(canonical) {
  lastCanonical = canonical;
  jsNotice = ''; // the page's notice was about an older state
  if (hashTimer !== null) return;
  const wait = Math.max(0, HASH_INTERVAL_MS - (performance.now() - lastHashWrite));
  hashTimer = setTimeout(writeHash, wait);
}

window.addEventListener('hashchange', () => {
  if (!handle || stopped) return;
  const s = hashState();
  if (s === lastCanonical) return;
  jsNotice = '';
  api.set(s).catch((e) => {
    jsNotice = `Bad state in the URL (${e.message}); showing the previous state instead.`;
    updateNotice();
  });
});

// --- The frame loop: first frame, waiters, state changes, notices ---------------------

let seenFrames = 0;
function onAnimationFrame() {
  if (stopped || checkPanic()) return;
  const frames = handle.frames();
  if (frames !== seenFrames) {
    seenFrames = frames;
    if (frames > 0 && api.firstFrameMs === null) {
      api.firstFrameMs = performance.now();
      if (lastCanonical === null) lastCanonical = handle.canonical();
      hideLoading();
      resolveReady();
    }
    if (frameWaiters.length) {
      const due = frameWaiters.filter((w) => frames > w.after);
      frameWaiters = frameWaiters.filter((w) => frames <= w.after);
      for (const w of due) w.resolve();
    }
    if (!hasOnChange) {
      const canonical = handle.canonical();
      if (lastCanonical !== null && canonical !== lastCanonical) canonicalChanged(canonical);
    }
    updateNotice();
  }
  requestAnimationFrame(onAnimationFrame);
}

// --- Start ------------------------------------------------------------------------------

function hasWebGL2() {
  try {
    return !!document.createElement('canvas').getContext('webgl2');
  } catch {
    return false;
  }
}

window.addEventListener('error', () => setTimeout(checkPanic, 0));
window.addEventListener('unhandledrejection', () => setTimeout(checkPanic, 0));

async function main() {
  if (!hasWebGL2()) return showNoWebGL("getContext('webgl2') returned null");
  try {
    await init();
    handle = new WebHandle();
    hasOnChange = typeof handle.on_change === 'function';
  } catch (e) {
    return showPanic(`The app could not be loaded: ${e && e.message ? e.message : e}`);
  }
  try {
    if (hasOnChange) {
      // Called from inside the app's frame: only note the string here, touch no handle method.
      handle.on_change((canonical) => canonicalChanged(canonical));
    }
    await handle.start(canvas, hashState());
  } catch (e) {
    if (checkPanic()) return;
    const message = String(e && e.message ? e.message : e);
    if (/webgl|getcontext|adapter|context/i.test(message)) return showNoWebGL(message);
    return showPanic(`The app could not start: ${message}`);
  }
  const poll = setInterval(() => {
    if (checkPanic()) clearInterval(poll);
  }, 250);
  requestAnimationFrame(onAnimationFrame);
}

main();
