// @ts-check
// The page around the wasm app (site/index.html loads this module): it starts the app on the
// canvas from the URL hash and makes it a good guest in a slide (README, "Hypercam in a slide
// deck"). One host (host.js: the wasm handle, the canvas, the paused state, the app's events)
// and one controller per concern, each bound to it (reveal.js's js/controllers/ are the model):
//
//   location.js  the URL hash <-> the state (schedule.js: when a change is written)
//   messages.js  postMessage with the embedding page (a deck)
//   keyboard.js  the deck's keys go to the deck; Tab, Ctrl+P, Ctrl+S are the browser's
//   focus.js     the app takes the keyboard only when given it; Esc gives it back
//   pointer.js   drags end when their release cannot be seen
//   context.js   a lost WebGL context pauses the view; an off-screen embed gives it back
//   scale.js     the slide's scale and the backing store
//   notice.js    loading, a panic, no WebGL2, the notices
//   corner.js    "Open in Hypercam ↗" with panel=none, and the corner it takes from the captions
//   mirror.js    the lesson and the numbers for screen readers
//   actions.js   save the picture, share (share.js), print a handout (handout.js)
//   motion.js    prefers-reduced-motion
//   api.js       window.hypercam
import init from '../pkg/hypercam_web.js';
import { Actions } from './actions.js';
import { api } from './api.js';
import { Context } from './context.js';
import { Corner } from './corner.js';
import { Focus } from './focus.js';
import { Host, errorText } from './host.js';
import { Keyboard } from './keyboard.js';
import { Location, hashState } from './location.js';
import { Messages } from './messages.js';
import { Mirror } from './mirror.js';
import { Motion } from './motion.js';
import { Notice } from './notice.js';
import { Pointer } from './pointer.js';
import { Scale } from './scale.js';
import { Share } from './share.js';

/** Can this browser make a WebGL2 context? Its largest texture side, or 0 (the test context is given back at once). */
function webGL2MaxSide() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return 0;
    const side = gl.getParameter(gl.MAX_TEXTURE_SIZE);
    const ext = gl.getExtension('WEBGL_lose_context');
    if (ext) ext.loseContext(); // one fewer live context towards the browser's limit
    return side > 0 ? side : 8192;
  } catch {
    return 0;
  }
}

const host = new Host(/** @type {HTMLCanvasElement} */ (document.getElementById('hypercam-canvas')), { embedded: window.parent !== window });
const notice = new Notice(host);
const focus = new Focus(host);
const share = new Share((el) => focus.restore(el));
const scale = new Scale(host);
const hypercam = api(host, notice);
const actions = new Actions(host, { notice, share, png: hypercam.png });
const controllers = [
  notice,
  new Location(host, notice),
  new Messages(host, { notice, scale }),
  new Keyboard(host, { share, print: () => actions.print() }),
  focus,
  new Pointer(host),
  new Context(host),
  scale,
  new Corner(host),
  new Mirror(host),
  share,
  actions,
  new Motion(host),
];
for (const c of controllers) c.bind();
window.hypercam = hypercam;

async function main() {
  const side = webGL2MaxSide();
  if (!side) return notice.noWebGL("getContext('webgl2') returned null", hashState());
  scale.setMaxSide(side);
  try {
    host.memory = (await init()).memory;
    // The phases of the start, for `npm run bench:web` (and the browser's performance panel).
    performance.mark('hypercam:wasm-ready');
  } catch (e) {
    return notice.failed(`The app could not be loaded: ${errorText(e)}`);
  }
  try {
    await host.start(hashState());
    performance.mark('hypercam:started');
  } catch (e) {
    if (host.panicMessage !== null) return host.panicked();
    const message = errorText(e);
    if (/webgl|getcontext|adapter|context/i.test(message)) return notice.noWebGL(message, hashState());
    return notice.failed(`The app could not start: ${message}`);
  }
}

main();
