// @ts-check
// `npm run pictures`: re-render the README's pictures with the release CLI. The trail is a
// slerp from the identity to q, computed by the CLI itself (`inspect`), not re-derived here.
import { execFileSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
execFileSync('cargo', ['build', '--release', '--locked', '-p', 'hypercam-core', '--bin', 'hypercam'], { cwd: root, stdio: 'inherit' });
const cli = join(root, 'target', 'release', 'hypercam');
const inspect = (state) => JSON.parse(execFileSync(cli, ['inspect', state], { encoding: 'utf8' }));

const q = '0.26,0.5,0.8,0.2';
const steps = 24;
const trail = [];
for (let i = 0; i <= steps; i++) {
  trail.push(inspect(`a=1,0,0,0&b=${q}&t=${i / steps}`).interp.slerp.join(','));
}
const state = `q=${q}&trail=${trail.join(';')}`;
execFileSync(cli, ['render', state, '-o', join(root, 'docs', 'hypercam.png'), '--size', '1280x640'], { stdio: 'inherit' });
console.log('docs/hypercam.png');

// One small picture per lesson, from the core's registry, into the lesson's own folder (its
// README shows it; the top-level README links them).
const lessons = JSON.parse(execFileSync(cli, ['lessons'], { encoding: 'utf8' }));
for (const l of lessons) {
  const picture = join('core', 'src', 'lessons', l.name, 'picture.png');
  execFileSync(cli, ['render', l.state, '-o', join(root, picture), '--size', '640x320', '--scale', '1'], { stdio: 'inherit' });
  console.log(picture);
}
