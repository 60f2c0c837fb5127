// @ts-check
// The Exercise card (issue 21, decision 84): when the state has an exercise (`ex=KIND`), its
// question, one labelled field per number of the answer, *Check*, hints one at a time, *Show
// the answer* (which `answers=hidden` removes) and *New exercise*, in HTML over the views, so every field is a
// real input (a phone's keyboard, a screen reader, the browser's own undo) and the verdict is
// read out by its live region. The kinds and the marking are the exercise module's (web/exercise,
// a wasm module of its own, fetched the first time a state has an exercise: the first view
// loads none of it), the same code as the CLI's `hypercam check`. `hypercam.answer()` comes
// here too, and each answer marked is posted to the embedding page (`answer`: a deck collects
// a room's answers).
import { Bindings } from './events.js';
import { errorText } from './host.js';
import { loadWasm } from './lazy.js';

const $ = (id) => document.getElementById(id);

/** The turn buttons of a `reach` exercise: the app's turns by name (its keys' steps), a symbol, words. */
const TURNS = [['left', '←', 'left'], ['right', '→', 'right'], ['up', '↑', 'up'], ['down', '↓', 'down'], ['roll-left', '⟲', 'rolling left'], ['roll-right', '⟳', 'rolling right']];

export class Exercises {
  #bindings = new Bindings();
  /** @type {any} the exercise shown (the module's pose()), null for none */
  #posed = null;
  /** @type {string | null | undefined} The exercise's own keys (the handle's exercise()): the card is posed again only when they change, not at every turn of the camera. */
  #key = null;
  /** Whether its answer may be shown (Show the answer, or a right check). */
  #revealed = false;
  /** @type {any} the last check's {verdict, said} */
  #marked = null;
  /** Refreshes in flight, so a late one does not undo a newer one. */
  #generation = 0;

  /**
   * @param {import('./host.js').Host} host
   * @param {{ post: (message: object) => void }} page  post: tells the embedding page
   */
  constructor(host, { post }) {
    this.host = host;
    this.post = post;
  }

  bind() {
    const b = this.#bindings;
    b.add(this.host.on('ready', () => this.refresh()));
    b.add(this.host.on('change', () => this.refresh()));
    b.listen($('exercise-form'), 'submit', (e) => {
      e.preventDefault(); // no navigation (form-action 'none'): Enter in a field checks
      this.answer(this.#typed()).catch(() => {}); // said in the card
    });
    b.listen($('exercise-hint'), 'click', () => this.#hint());
    b.listen($('exercise-show'), 'click', () => this.#reveal());
    b.listen($('exercise-new'), 'click', () => this.#next());
    b.listen($('exercise-fold'), 'click', () => this.#fold());
    b.listen(window, 'resize', () => this.#place());
  }

  unbind() {
    this.#bindings.release();
  }

  /** @type {typeof import('../pkg/hypercam_exercise.js') | null} The module, once it is ready (for the browser's own Print, which cannot wait). */
  ready = null;

  /** The module, loading it the first time. */
  load = loadWasm(() => import('../pkg/hypercam_exercise.js'), (m) => {
    this.ready = m;
  });

  /**
   * What a picture of the state `canonical` says below its views: its exercise's card (the
   * module's pose().card), '' without one. Rejects naming the key when it cannot be posed.
   * @param {string} canonical
   * @param {string | undefined} exercise  its exercise's own keys (the handle's exercise() for it)
   * @returns {Promise<string>}
   */
  async card(canonical, exercise) {
    if (!exercise) return '';
    await this.load();
    return /** @type {string} */ (this.cardNow(canonical, exercise));
  }

  /**
   * The same now, or null while the module is not loaded yet.
   * @param {string} canonical
   * @param {string | undefined} exercise
   * @returns {string | null}
   */
  cardNow(canonical, exercise) {
    if (!exercise) return '';
    if (!this.ready) return null;
    return JSON.parse(this.ready.pose(canonical)).card;
  }

  /**
   * Shows the card of the state drawn (or hides it), loading the module for the first one;
   * nothing to do while the exercise stays the same (the camera turning).
   */
  async refresh() {
    const h = this.host.handle;
    const key = h ? h.exercise() : undefined;
    if (key === this.#key) return;
    this.#key = key;
    const generation = ++this.#generation;
    if (!key) return this.#show(null);
    let posed;
    try {
      posed = JSON.parse((await this.load()).pose(h.canonical()));
    } catch (e) {
      if (generation !== this.#generation) return;
      this.#key = null; // tried again at the next change (a module that failed to load)
      this.#show({ error: errorText(e) });
      return;
    }
    if (generation === this.#generation) this.#show(posed);
  }

  /**
   * Marks `text` (the ANSWER syntax) to the exercise shown: the card says the verdict, the
   * camera turns to the answer's rotation, the parent is told; resolves with the verdict (the
   * CLI's `check` JSON) once a frame has drawn it. Rejects naming the key or the field.
   * @param {string} text
   */
  async answer(text) {
    const h = this.host.need();
    const m = await this.load().catch((e) => {
      throw new Error(`answer(): the exercise module could not be loaded (${errorText(e)})`);
    });
    const canonical = h.canonical();
    let marked;
    try {
      marked = JSON.parse(m.check(canonical, String(text)));
    } catch (e) {
      if (this.#posed) this.#say({ error: errorText(e) });
      throw new Error(`answer(): ${errorText(e)}`);
    }
    if (!this.#posed) {
      this.#key = null; // pose it now (its first pose may still be loading)
      await this.refresh();
    }
    this.#fill(String(text));
    this.#marked = marked;
    // The state after it (the camera turned to a rotation; the same state for a point): the
    // frame that draws it also shows the numbers again after a right answer.
    const drawn = this.host.set(marked.state);
    if (marked.verdict.correct) this.#reveal();
    else this.#say(marked);
    await drawn;
    this.post({ namespace: 'hypercam', eventName: 'answer', answer: String(text).trim(), verdict: marked.verdict, state: h.canonical() });
    return marked.verdict;
  }

  /** The card of a new exercise, `posed` (the module's pose(), or `{error}`), or no card for null. */
  #show(posed) {
    const card = $('exercise');
    if (!posed) {
      card.hidden = true;
      this.#posed = null;
      return;
    }
    card.hidden = false;
    this.#posed = posed.error ? null : posed;
    this.#revealed = false;
    this.#marked = null;
    $('exercise-title').textContent = posed.error ? 'Exercise' : `Exercise · ${posed.title}`;
    $('exercise-question').textContent = posed.error ? `This exercise cannot be posed: ${posed.error}` : posed.question;
    const fields = $('exercise-fields');
    fields.replaceChildren();
    fields.dataset.form = posed.form || '';
    if (posed.kind === 'reach') {
      const p = document.createElement('p');
      p.textContent = 'Your answer is the camera\'s orientation: turn it, then Check.';
      const turns = document.createElement('div');
      turns.className = 'exercise-turns';
      for (const [name, symbol, words] of TURNS) {
        const button = document.createElement('button');
        button.type = 'button';
        button.id = `exercise-turn-${name}`;
        button.textContent = symbol;
        button.setAttribute('aria-label', `Turn the camera ${words} by 15°`);
        button.title = `Turn ${words} by 15°`;
        button.addEventListener('click', () => this.host.handle?.turn(name));
        turns.append(button);
      }
      fields.append(p, turns);
    }
    else for (const [i, name] of (posed.fields || []).entries()) {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'text';
      input.id = `exercise-field-${i + 1}`;
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.setAttribute('autocapitalize', 'off');
      label.htmlFor = input.id;
      label.textContent = name;
      fields.append(label, input);
    }
    $('exercise-form').hidden = !!posed.error;
    $('exercise-verdict').textContent = '';
    $('exercise-verdict').className = '';
    $('exercise-answer').hidden = true;
    $('exercise-show').hidden = !!posed.answers_hidden;
    $('exercise-hints').replaceChildren();
    $('exercise-hint').hidden = !(posed.hints || []).length;
    this.#place();
  }

  /**
   * Where the card goes: while the answer is kept back the side panel has nothing but the state
   * string, so the card sits over it, bottom left, and leaves the views (the hypersphere above
   * all) in sight; else, or without a side panel, over the views at the bottom right.
   */
  #place() {
    const h = this.host.handle;
    const card = $('exercise');
    if (!h || card.hidden) return;
    const layout = JSON.parse(h.layout() || 'null');
    const views = layout ? Object.values(layout.views || {}) : [];
    const left = views.length ? Math.min(...views.map((v) => v.x)) : 0;
    const beside = !this.#revealed && h.panel_mode() === 'open' && left >= 260;
    card.classList.toggle('beside', beside);
    if (beside) card.style.setProperty('--panel-width', `${left}px`);
  }

  /** The next hint, below those shown (the button goes with the last one). */
  #hint() {
    const hints = (this.#posed && this.#posed.hints) || [];
    const list = $('exercise-hints');
    const next = hints[list.children.length];
    if (next === undefined) return;
    const li = document.createElement('li');
    li.textContent = next;
    list.append(li);
    $('exercise-hint').hidden = list.children.length >= hints.length;
  }

  /** The answer in the ANSWER syntax: the fields after the form's name; for reach, the camera. */
  #typed() {
    if (!this.#posed) return '';
    if (this.#posed.kind === 'reach') return `q=${JSON.parse(this.host.need().state()).q.join(',')}`;
    const values = [...$('exercise-fields').querySelectorAll('input')].map((i) => /** @type {HTMLInputElement} */ (i).value.trim());
    return `${this.#posed.form}=${values.join(',')}`;
  }

  /** The fields from an answer given to answer() (its numbers, where the form is the card's). */
  #fill(text) {
    const [form, numbers] = text.trim().split('=');
    if (!this.#posed || form !== this.#posed.form || numbers === undefined) return;
    const inputs = [...$('exercise-fields').querySelectorAll('input')];
    numbers.split(',').forEach((v, i) => {
      if (inputs[i]) /** @type {HTMLInputElement} */ (inputs[i]).value = v.trim();
    });
  }

  /** The verdict in the card (its live region reads it out), without the right answer until it may be shown. */
  #say(marked) {
    const p = $('exercise-verdict');
    if (marked.error) {
      p.textContent = `Not marked: ${marked.error}`;
      p.className = 'wrong';
      return;
    }
    p.textContent = this.#revealed ? marked.verdict.message : marked.said;
    p.className = marked.verdict.correct ? 'right' : 'wrong';
  }

  /** Shows the answer, and tells the app to show its numbers again. */
  #reveal() {
    if (!this.#posed) return;
    this.#revealed = true;
    $('exercise-answer').textContent = `The answer: ${this.#posed.answer}`;
    $('exercise-answer').hidden = false;
    $('exercise-show').hidden = true;
    if (this.#marked) this.#say(this.#marked);
    this.host.handle?.reveal_exercise();
    this.#place();
  }

  /** The next exercise of the same kind. */
  async #next() {
    const h = this.host.need();
    try {
      await this.host.set((await this.load()).next(h.canonical()));
    } catch (e) {
      this.#say({ error: errorText(e) });
    }
  }

  /** Folds the card down to its title (a slide's views are small), or opens it again. */
  #fold() {
    const card = $('exercise');
    const folded = card.classList.toggle('folded');
    $('exercise-fold').setAttribute('aria-expanded', String(!folded));
    $('exercise-fold').textContent = folded ? '▸' : '▾';
  }
}
