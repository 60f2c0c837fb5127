// @ts-check
// The page's JavaScript as shipped: without its comments and indentation, every line where it
// was (a stack trace's line number is the source's). `npm run build` writes site/**/*.js and
// the wasm-bindgen glue into dist/ so: about 13 KB less brotli in the first view, 30 % of its
// JS. The tokens are those of the source, one for one (tests/node/strip-js.test.mjs checks it
// on every file shipped); only the space between them changes: each gap becomes its line
// breaks, or one space (two names or numbers must stay apart; elsewhere it is kept for safety
// around `+ +` and `- -`), or nothing when there was none.
import { tokenize } from './single-file.mjs';

/**
 * @param {string} src  a script or module
 * @param {string} [file]  for the tokenizer's errors
 * @returns {string}
 */
export function stripJs(src, file = '<input>') {
  let out = '';
  let at = 0;
  for (const tok of tokenize(src, file)) {
    const gap = src.slice(at, tok.start);
    const breaks = gap.split('\n').length - 1;
    out += breaks ? '\n'.repeat(breaks) : gap.length ? ' ' : '';
    out += src.slice(tok.start, tok.end);
    at = tok.end;
  }
  // The end of the file: its last line break, if it had one.
  return out + (src.slice(at).includes('\n') ? '\n' : '');
}
