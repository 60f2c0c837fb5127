// @ts-check
// `npm run screenshot`: the README's picture of the page, taken in headless Chromium from the
// built site (run `npm run build` first), with a state that shows a dragged path on S³.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { DIST, ROOT } from './build.mjs';
import { launch, settle } from '../tests/e2e/support/helpers.mjs';

if (!existsSync(join(DIST, 'index.html'))) {
  console.error('screenshot: dist/ is missing; run `npm run build` first');
  process.exit(1);
}
const out = join(ROOT, 'docs', 'page.png');
const site = await launch();
try {
  const page = await site.newPage('q=0.9,0.1,0.3,0.1');
  // A drag from the ball's centre, so the picture shows the trail of q on the hypersphere.
  const { arcball } = await page.evaluate(() => window.hypercam.layout());
  const [cx, cy] = arcball.center;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let i = 1; i <= 24; i++) {
    await page.mouse.move(cx + i * 0.035 * arcball.radius, cy - i * 0.02 * arcball.radius);
  }
  await page.mouse.up();
  await settle(page);
  await page.screenshot({ path: out });
  console.log(out.replace(ROOT + '/', ''));
} finally {
  await site.close();
}
