// @ts-check
// Runs before `npm test` (npm's pretest): installs the npm devDependencies (playwright-core,
// typescript) on a fresh clone and checks that there is a Chromium for the browser tests,
// before the long cargo run.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(join(root, 'package.json'));
try {
  require.resolve('playwright-core');
  require.resolve('typescript/package.json');
} catch {
  console.log('== npm ci (playwright-core, to drive Chromium; typescript, for npm run lint:js)');
  execFileSync('npm', ['ci', '--no-audit', '--no-fund'], { cwd: root, stdio: 'inherit' });
}
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromium)) {
  console.error(`test: the browser tests need Chromium at ${chromium}: install it (Debian/Ubuntu: apt-get install chromium) or set CHROMIUM=/path/to/chromium`);
  process.exit(1);
}
