// @ts-check
// `npm run measure`: the time from navigation to the app's first frame in headless Chromium
// (WebGL2 on SwiftShader), median of N loads (default 7; `--loads N`), each in a fresh tab
// of a fresh profile (nothing cached) and then reloaded (cached, revalidated with 304s), and
// the sizes of what is sent. Run `npm run build` first.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { DIST, sizes } from './build.mjs';
import { launch, median, ready } from '../tests/e2e/support/helpers.mjs';

let loads = 7;
const args = process.argv.slice(2);
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--loads') loads = Number(args[++i]);
  else throw new Error(`measure.mjs: unknown argument ${args[i]} (--loads N)`);
}
if (!existsSync(join(DIST, 'index.html'))) {
  console.error('measure: dist/ is missing; run `npm run build` first');
  process.exit(1);
}

const fmt = (xs) => `median ${median(xs).toFixed(0)} ms (min ${Math.min(...xs).toFixed(0)}, max ${Math.max(...xs).toFixed(0)}; ${xs.map((x) => x.toFixed(0)).join(', ')})`;

const cold = [];
const warm = [];
for (let i = 0; i < loads; i++) {
  const browser = await launch(); // a fresh profile: an empty HTTP cache
  try {
    const page = await browser.newPage('');
    cold.push(await page.evaluate(() => window.hypercam.firstFrameMs));
    await page.reload();
    await ready(page);
    warm.push(await page.evaluate(() => window.hypercam.firstFrameMs));
    if (page.consoleErrors.length) console.warn('console errors:', page.consoleErrors);
  } finally {
    await browser.close();
  }
}

console.log(`navigation → first frame, ${loads} loads, headless Chromium (SwiftShader), 1280x720:`);
console.log(`  cold cache: ${fmt(cold)}`);
console.log(`  reload:     ${fmt(warm)}`);
console.log('\n' + sizes().text);
