// The page and the example deck run under their Content-Security-Policy without a single
// violation: no inline script or style of ours, nothing from another origin, and the only
// inline style attributes are the two of eframe the policy names by hash.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { launch, settle, watch } from '../support/helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

/** Opens `path` with a listener for CSP violations installed before any script runs. */
async function open(path) {
  const page = watch(await browser.context.newPage());
  await page.addInitScript(() => {
    window.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`));
  });
  await page.goto(browser.origin + path);
  return page;
}

test('the app runs under its policy with no violation, and has a policy', async () => {
  const page = await open('/#lesson=doublecover&q=0.5,0.5,0.5,0.5&panel=closed');
  await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 30_000 });
  await settle(page);
  const csp = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.content || '');
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.match(csp, /require-trusted-types-for 'script'/);
  assert.doesNotMatch(csp, /'unsafe-inline'/);
  assert.deepEqual(await page.evaluate(() => window.__violations), []);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('the example deck runs under its policy with no violation', async () => {
  const page = await open('/deck/#/1');
  await page.waitForFunction(() => typeof Reveal !== 'undefined' && Reveal.isReady(), null, { timeout: 30_000 });
  const frame = page.frames().find((f) => f !== page.mainFrame() && f.url().includes('index.html'));
  assert.ok(frame, 'the slide has its app');
  await frame.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 30_000 });
  assert.deepEqual(await page.evaluate(() => window.__violations), []);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
