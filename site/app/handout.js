// @ts-check
// The print handout: what Ctrl+P (or the browser's Print) puts on paper instead of a canvas,
// which prints blank: the picture of the current state (the CLI's renderer, from png()),
// the state string and its link, the lesson's title and text, and the numbers panel as a
// table. The print stylesheet (style.css, @media print) shows only this section.

const $ = (id) => document.getElementById(id);

export class Handout {
  /** @type {string | null} the picture's blob: URL */
  #pictureUrl = null;
  /** @type {string | null} the canonical state the handout shows */
  #filledFor = null;

  /** Does the handout show `canonical` already? @param {string} canonical */
  shows(canonical) {
    return this.#filledFor === canonical;
  }

  /**
   * Fills the handout for a state; resolves when the picture is decoded (so a print started
   * then has it).
   * @param {{ canonical: string, link: string, png: Uint8Array, title: string, text: string, numbers: [string, string][] }} h
   */
  fill(h) {
    $('handout-title').textContent = h.title;
    $('handout-text').textContent = h.text;
    $('handout-text').hidden = h.text === '';
    $('handout-state').textContent = h.canonical === '' ? "'' (the default state)" : h.canonical;
    const link = /** @type {HTMLAnchorElement} */ ($('handout-link'));
    link.href = h.link;
    link.textContent = h.link;
    const body = $('handout-numbers');
    body.replaceChildren(...h.numbers.map(([label, value]) => {
      const row = document.createElement('tr');
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = String(label);
      const td = document.createElement('td');
      td.textContent = String(value);
      row.append(th, td);
      return row;
    }));
    const img = /** @type {HTMLImageElement} */ ($('handout-picture'));
    if (this.#pictureUrl) URL.revokeObjectURL(this.#pictureUrl);
    this.#pictureUrl = URL.createObjectURL(new Blob([/** @type {BlobPart} */ (h.png)], { type: 'image/png' }));
    img.src = this.#pictureUrl;
    this.#filledFor = h.canonical;
    document.body.classList.add('handout'); // the print stylesheet prints it from now on
    return img.decode().catch(() => {});
  }
}
