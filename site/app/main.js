// @ts-check
// The page around the wasm app (site/index.html loads this module): one host (host.js: the
// wasm handle, the canvas, the paused state, the app's events) and one controller per concern
// bound to it, as reveal.js's js/controllers/ are: location (the URL hash; schedule.js says
// when), messages (the deck), keyboard, focus, pointer (drags that end), context (a lost WebGL
// context), scale (the slide's scale), notice, corner (the corner link), mirror (screen
// readers), actions (save, share, print), pictures (the picture module, loaded on first use),
// exercises (the Exercise card and its module, loaded with the first exercise), conventions
// (the conventions view's module, loaded when it first shows code), motion
// (reduced motion) and api (window.hypercam).
import init from '../pkg/hypercam_web.js';
import { Actions } from './actions.js';
import { api } from './api.js';
import { Context } from './context.js';
import { ConventionsModule } from './conventions.js';
import { Corner } from './corner.js';
import { Exercises } from './exercise.js';
import { Focus } from './focus.js';
import { Host, errorText } from './host.js';
import { Keyboard } from './keyboard.js';
import { Location, hashState } from './location.js';
import { Messages } from './messages.js';
import { Mirror } from './mirror.js';
import { Motion } from './motion.js';
import { Notice } from './notice.js';
import { PictureModule } from './picture.js';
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
// The picture module is prefetched when the page is idle after its first frame, unless a test
// turns that off (`window.hypercamOptions = { prefetch: false }` before the page's scripts run).
const options = /** @type {any} */ (window).hypercamOptions || {};
const messages = new Messages(host, { notice, scale });
const exercises = new Exercises(host, { post: (m) => messages.post(m) });
const pictures = new PictureModule(host, { prefetch: options.prefetch !== false, cards: exercises });
const hypercam = api(host, notice, pictures, exercises);
const actions = new Actions(host, { notice, share, png: hypercam.png, pictures });
const controllers = [
  notice,
  new Location(host, notice),
  messages,
  new Keyboard(host, { share, print: () => actions.print() }),
  focus,
  new Pointer(host),
  new Context(host),
  scale,
  new Corner(host),
  new Mirror(host),
  share,
  actions,
  pictures,
  exercises,
  new ConventionsModule(host, { notice }),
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
