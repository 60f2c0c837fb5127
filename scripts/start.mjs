// `npm start`: build the release `hypercam` CLI and render the default state, printing how to
// use it. (The browser app is the next milestone; when it lands this script builds and serves
// the site instead.)
import { execFileSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const run = (cmd, args) => execFileSync(cmd, args, { cwd: root, stdio: 'inherit' });

run('cargo', ['build', '--release', '--locked', '-p', 'hypercam-core', '--bin', 'hypercam']);
const cli = join(root, 'target', 'release', 'hypercam');
mkdirSync(join(root, 'target', 'pictures'), { recursive: true });
const out = join(root, 'target', 'pictures', 'default.png');
run(cli, ['render', '', '-o', out]);
console.log(`
Rendered the default state to ${out}
Try:
  ${cli} render 'model=euler&euler=30,90,0' -o lock.png
  ${cli} inspect 'q=1,1,0,0'
`);
