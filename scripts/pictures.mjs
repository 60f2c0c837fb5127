// `npm run pictures`: re-render the README's pictures with the release CLI.
import { execFileSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
execFileSync('cargo', ['build', '--release', '--locked', '-p', 'hypercam-core', '--bin', 'hypercam'], { cwd: root, stdio: 'inherit' });
const cli = join(root, 'target', 'release', 'hypercam');
const pictures = [
  ['hypercam.png', 'q=0.8535533905932737,0.1464466094067262,0.3535533905932738,0.3535533905932738&trail=1,0,0,0;0.9914448613738104,0,0.13052619222005157,0;0.9659258262890683,0.0333,0.25881904510252074,0.05;0.9238795325112867,0.07,0.3826834323650898,0.12;0.8880,0.11,0.37,0.25', ['--size', '1280x640']],
];
for (const [name, state, extra] of pictures) {
  execFileSync(cli, ['render', state, '-o', join(root, 'docs', name), ...extra], { stdio: 'inherit' });
  console.log(`docs/${name}`);
}
