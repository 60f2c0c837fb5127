// @ts-check
// What the app asks the page to do (decisions 59-61): save the picture (picture.js), share
// (share.js), and print a handout (handout.js) on Ctrl+P or the browser's own Print.
import { Bindings } from './events.js';
import { errorText } from './host.js';
import { Handout } from './handout.js';
import { stateUrl } from './location.js';
import { FREE_CAMERA_TITLE, lessonInfo } from './mirror.js';
import { DEFAULT_SIZE, download, pictureName } from './picture.js';

export class Actions {
  #bindings = new Bindings();
  #handout = new Handout();
  /** @type {Map<string, any>} the lessons' texts, by name */
  #texts = new Map();

  /**
   * @param {import('./host.js').Host} host
   * @param {{ notice: import('./notice.js').Notice, share: import('./share.js').Share,
   *   png: (options?: object) => Promise<Uint8Array>, pictures: import('./picture.js').PictureModule }} page
   *   png: the API's png(); pictures: the picture module (the QR code, the handout's picture)
   */
  constructor(host, { notice, share, png, pictures }) {
    this.host = host;
    this.notice = notice;
    this.share = share;
    this.png = png;
    this.pictures = pictures;
  }

  bind() {
    const b = this.#bindings;
    b.add(this.host.on('action', (name) => {
      if (name === 'save-picture') this.savePicture();
      else if (name === 'share') this.openShare();
    }));
    // The browser's own Print (its menu) cannot wait: the handout is filled now if it is out
    // of date and the picture module is loaded (its picture may then still be decoding: Ctrl+P,
    // which waits for both, is the sure way).
    b.listen(window, 'beforeprint', () => {
      const h = this.host;
      if (!this.pictures.ready || !h.live || h.firstFrameMs === null || this.#handout.shows(h.handle.canonical())) return;
      try {
        this.#fill();
      } catch {
        // printed without the picture
      }
    });
  }

  unbind() {
    this.#bindings.release();
  }

  savePicture() {
    const name = pictureName(this.host.handle.lesson());
    this.png().then((bytes) => download(bytes, name), (e) => this.notice.show(`The picture could not be saved (${errorText(e)}).`));
  }

  openShare() {
    const h = this.host.handle;
    this.share.show({ link: h.link_state(), embed: h.embed_state() }, (text) => this.pictures.qr(text));
  }

  /** Prints the handout once its picture is ready. */
  async print() {
    try {
      await this.#prepare();
    } catch (e) {
      this.notice.show(`The handout's picture could not be made (${errorText(e)}); printing without it.`);
    }
    window.print();
  }

  /** The handout of the state last drawn; resolves once its picture is made and decoded. */
  async #prepare() {
    const h = this.host.handle;
    // The modules its picture needs (an exercise's card is the exercise module's), then all of
    // it in one task.
    await Promise.all([this.pictures.load(), this.pictures.cards.card(h.canonical(), h.exercise())]);
    return this.#fill();
  }

  /**
   * The handout of the state last drawn, its picture made now (in the same task as the text,
   * so both are of one state); resolves once it is decoded. Throws while a module the picture
   * needs is not loaded.
   */
  #fill() {
    const h = this.host.handle;
    const png = this.pictures.pngNow(h.canonical(), h.exercise(), { ...DEFAULT_SIZE, scale: undefined });
    if (png === null) throw new Error('the picture module is not loaded yet');
    const info = lessonInfo(h, this.#texts);
    const title = info ? `Hypercam: ${info.title}` : FREE_CAMERA_TITLE;
    return this.#handout.fill({
      canonical: h.canonical(),
      link: stateUrl(h.link_state()),
      png,
      title,
      text: info ? info.text : '',
      numbers: JSON.parse(h.numbers() || 'null') || [],
    });
  }
}
