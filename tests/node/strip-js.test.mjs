// @ts-check
// The shipped JavaScript (scripts/strip-js.mjs): every file the build ships, stripped, has the
// same tokens on the same lines as its source, and the comments are gone.
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { tokenize } from '../../scripts/single-file.mjs';
import { stripJs } from '../../scripts/strip-js.mjs';
import { DIST, ROOT } from '../paths.mjs';

/** The .js files under `dir`. */
const scripts = (dir) => readdirSync(dir, { withFileTypes: true, recursive: true })
  .filter((e) => e.isFile() && e.name.endsWith('.js')).map((e) => join(e.parentPath, e.name));

test('a stripped file has the source\'s tokens, each on its line, and no comment', () => {
  const files = [...scripts(join(ROOT, 'site')), ...scripts(join(DIST, 'pkg'))];
  assert.ok(files.length > 20, `the site's scripts and the glue: ${files.length}`);
  for (const file of files) {
    const src = readFileSync(file, 'utf8');
    const out = stripJs(src, file);
    const a = tokenize(src, file).map((t) => [t.type, t.value, t.line]);
    const b = tokenize(out, file).map((t) => [t.type, t.value, t.line]);
    assert.deepEqual(b, a, file);
    assert.equal(out.split('\n').length, src.split('\n').length, `${file}: its lines`);
    assert.ok(out.length < src.length || !/\/[/*]/.test(src), `${file}: shorter`);
  }
});

test('what a gap becomes: its line breaks, one space, or nothing', () => {
  const src = '// @ts-check\nconst a = 1; /* one\n two */ const b = a  +  +a;\nreturn/**/x;\n  /re/g.test(`${a} // not a comment`)\n';
  assert.equal(stripJs(src), '\nconst a = 1;\nconst b = a + +a;\nreturn x;\n/re/g.test(`${a} // not a comment`)\n');
});
