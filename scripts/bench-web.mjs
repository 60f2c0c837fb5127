// @ts-check
// `npm run bench:web`: what the app costs in the browser, side by side with a baseline, in
// headless Chromium (WebGL2 on SwiftShader). Run after `npm run build` (the npm script does).
//
// The baseline is web/baseline/ (crate hypercam-baseline): the barest eframe + wgpu app with one paint
// callback (one triangle, turned by a drag), built here into target/bench-web/baseline/ and
// never shipped. Every figure of the app is printed with its ratio to the baseline's, measured
// in the same run, in the same browser.
//
// For each size (1280x720 and 1920x1080) and each page (the baseline, the free camera, each
// lesson's opening state), in one page load:
//   idle frames     frames drawn in 5 s with nothing happening (`--idle-ms`)
//   frames / move   frames drawn per pointer move of a drag in the world view (`--moves`
//                   moves around a circle, each waited out until the page is quiet: every
//                   frame a move causes is counted, none is merged with the next move's)
//   passes / move   the app's `ui()` passes per move (`frames()`; egui may run a pass that
//                   paints nothing)
//   script ms       main-thread script time per drag frame (CDP Performance.getMetrics
//                   ScriptDuration over the drag / frames drawn); `task ms`: all main-thread
//                   task time (TaskDuration), style, layout and GC included
//   draws, upload   WebGL draw calls and bytes uploaded (buffers, textures) per drag frame;
//                   `app upload` and `egui upload` split it by whose draws use the buffer or
//                   texture (egui's indexed meshes, the app's array draws: gl-frames.mjs)
//   GL calls        every call on the WebGL2 context per drag frame (state, binds, uniforms,
//                   draws, uploads: what the wgpu GLES queue turns a frame into)
//   JS heap         JSHeapUsedSize after the drag (the wasm memory is not in it)
// A frame is a task that issued WebGL draw calls (tests/e2e/support/gl-frames.mjs), counted the same
// way for both apps. Then, at the first size, the free camera again after `--history-s`
// seconds of a fast drag (moves as fast as the browser takes them; the trail is full and has
// turned over many times), to show that the cost per frame does not grow with the history.
//
// First frame: navigation to the first frame drawn (the page's `firstFrameMs`), median of
// `--loads` cold loads (a fresh browser and profile each: nothing cached, no shader cache),
// the app and the baseline alternating, at each size, for the free camera (`--first-frame
// all`: for every lesson's opening state too). `at rest`: the last frame of the start (the
// frames that finish it), once 1.5 s passed without another; `frames`: how many the start took.
//
// Options: --moves N (60) --loads N (9) --idle-ms MS (5000) --history-s S (20)
//          --sizes WxH,WxH (1280x720,1920x1080) --pages free,LESSON,... (all)
//          --first-frame free|all|none (free) --drags all|none (all: the drag tables)
//          --json FILE (also write the figures as JSON)
//          --dist DIR (another build of the site to measure, e.g. an older commit's)
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { DIST, ROOT, ensureWasmBindgen, ensureWasmTarget, sizes } from './build.mjs';
import { serve } from './serve.mjs';
import { layout, lessonRegistry, median, startChromium } from '../tests/e2e/support/helpers.mjs';
import { circleFor, circlePoint, countGlFrames, dragInSteps, glCounts, untilQuiet } from '../tests/e2e/support/gl-frames.mjs';

const BASELINE = join(ROOT, 'target', 'bench-web', 'baseline');
/** The transfer floor of issue 12: 1.66 MB of brotli for everything the page loads. */
const FLOOR_BYTES = 1.66e6;

const opts = { moves: 60, loads: 9, idleMs: 5000, historyS: 20, sizes: '1280x720,1920x1080', pages: 'all', firstFrame: 'free', drags: 'all', json: '', dist: DIST };
{
  const args = process.argv.slice(2);
  const names = { '--moves': 'moves', '--loads': 'loads', '--idle-ms': 'idleMs', '--history-s': 'historyS', '--sizes': 'sizes', '--pages': 'pages', '--first-frame': 'firstFrame', '--drags': 'drags', '--json': 'json', '--dist': 'dist' };
  for (let i = 0; i < args.length; i++) {
    const key = names[args[i]];
    if (!key || i + 1 >= args.length) {
      console.error(`bench-web: unknown or incomplete argument ${args[i]} (${Object.keys(names).join(', ')})`);
      process.exit(2);
    }
    const value = args[++i];
    opts[key] = typeof opts[key] === 'number' ? Number(value) : value;
    if (typeof opts[key] === 'number' && !(Number.isInteger(opts[key]) && opts[key] >= 0)) {
      console.error(`bench-web: ${args[i - 1]} wants a whole number, not ${value}`);
      process.exit(2);
    }
  }
  if (!['free', 'all', 'none'].includes(opts.firstFrame)) {
    console.error(`bench-web: --first-frame is free, all or none, not ${opts.firstFrame}`);
    process.exit(2);
  }
  if (!['all', 'none'].includes(opts.drags)) {
    console.error(`bench-web: --drags is all or none, not ${opts.drags}`);
    process.exit(2);
  }
}
const SIZES = opts.sizes.split(',').map((s) => {
  const m = s.match(/^(\d+)x(\d+)$/);
  if (!m) {
    console.error(`bench-web: a size is WIDTHxHEIGHT, not ${s}`);
    process.exit(2);
  }
  return { width: Number(m[1]), height: Number(m[2]) };
});

if (!existsSync(join(opts.dist, 'index.html'))) {
  console.error(`bench-web: ${opts.dist} has no index.html; run \`npm run build\` first`);
  process.exit(1);
}

/** The baseline's page: a full-window canvas, and the part of `window.hypercam` the bench reads. */
const BASELINE_PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Bench baseline: bare eframe + wgpu</title><link rel="icon" href="data:,">
<style>html, body { margin: 0; height: 100%; overflow: hidden } canvas { position: fixed; inset: 0; width: 100%; height: 100%; display: block }</style>
</head><body><canvas id="canvas"></canvas>
<script type="module">
import init, { Baseline } from './pkg/hypercam_baseline.js';
let handle = null;
const api = { firstFrameMs: null, frames: () => (handle ? handle.frames() : 0) };
api.ready = new Promise((resolve) => {
  const tick = () => {
    if (handle && handle.frames() > 0) {
      api.firstFrameMs = performance.now();
      performance.mark('hypercam:first-frame');
      resolve();
    } else requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
});
window.hypercam = api;
await init();
performance.mark('hypercam:wasm-ready');
handle = new Baseline();
await handle.start(document.getElementById('canvas'));
performance.mark('hypercam:started');
</script></body></html>
`;

/** Builds the baseline app (the wasm-release profile and wasm-bindgen flags of the site). */
function buildBaseline() {
  ensureWasmTarget();
  const bindgen = ensureWasmBindgen();
  const quietRun = (cmd, args) => execFileSync(cmd, args, { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
  console.log('== building the baseline (web/baseline/)');
  quietRun('cargo', ['build', '--quiet', '--profile', 'wasm-release', '--target', 'wasm32-unknown-unknown', '-p', 'hypercam-baseline', '--locked']);
  const wasm = join(ROOT, 'target', 'wasm32-unknown-unknown', 'wasm-release', 'hypercam_baseline.wasm');
  rmSync(BASELINE, { recursive: true, force: true });
  mkdirSync(BASELINE, { recursive: true });
  quietRun(bindgen, [wasm, '--out-dir', join(BASELINE, 'pkg'), '--target', 'web', '--no-typescript', '--remove-name-section', '--remove-producers-section']);
  writeFileSync(join(BASELINE, 'index.html'), BASELINE_PAGE);
}

/** The CDP metrics the figures use: script and task time (s), JS heap (bytes). */
async function metrics(cdp) {
  const { metrics: list } = await cdp.send('Performance.getMetrics');
  const get = (name) => list.find((m) => m.name === name)?.value ?? NaN;
  return { script: get('ScriptDuration'), task: get('TaskDuration'), heap: get('JSHeapUsedSize') };
}

/** Where a drag goes: the app's world view (or its first view), the baseline's whole canvas. */
async function dragRect(page, isBaseline, size) {
  if (isBaseline) return { x: 0, y: 0, w: size.width, h: size.height };
  const views = (await layout(page)).views;
  return views.world ?? views.camera ?? Object.values(views)[0];
}

/** A settled drag's figures: per move and per frame. */
async function measureDrag(page, cdp, rect, moves) {
  const snapshot = async () => ({ ...(await metrics(cdp)), passes: await page.evaluate(() => window.hypercam.frames()) });
  const drag = await dragInSteps(page, rect, moves, { snapshot });
  const frames = Math.max(drag.frames, 1);
  return {
    framesPerMove: drag.frames / moves,
    passesPerMove: (drag.end.passes - drag.start.passes) / moves,
    scriptMsPerFrame: ((drag.end.script - drag.start.script) * 1000) / frames,
    taskMsPerFrame: ((drag.end.task - drag.start.task) * 1000) / frames,
    drawsPerFrame: drag.draws / frames,
    glCallsPerFrame: drag.calls / frames,
    uploadKiBPerFrame: drag.uploadBytes / 1024 / frames,
    appUploadKiBPerFrame: drag.appUploadBytes / 1024 / frames,
    eguiUploadKiBPerFrame: drag.eguiUploadBytes / 1024 / frames,
    heapMiB: drag.end.heap / 1024 / 1024,
  };
}

/** One page load: idle, a drag, and (`history`) a drag again after many fast moves. */
async function measurePage(context, target, size, { history = 0 } = {}) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(target.url);
  await page.waitForFunction(() => window.hypercam && window.hypercam.frames() > 0, null, { timeout: 60_000, polling: 50 });
  await page.evaluate(() => window.hypercam.ready);
  await untilQuiet(page);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');

  const idle0 = await glCounts(page);
  await page.waitForTimeout(opts.idleMs);
  const idleFrames = (await glCounts(page)).frames - idle0.frames;

  const rect = await dragRect(page, target.baseline, size);
  /** @type {any} */
  const result = { idleFrames, ...(await measureDrag(page, cdp, rect, opts.moves)) };
  if (history) {
    // A long drag, as fast as the browser takes the moves (they merge into fewer frames).
    const c = { x: rect.x + rect.w / 2, y: rect.y + rect.h / 2 };
    const r = Math.min(rect.w, rect.h) / 4;
    const start = circlePoint(c, r, 0, 60);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    const frames0 = (await glCounts(page)).frames;
    const moves = await circleFor(page, c, r, history * 1000);
    await page.mouse.up();
    await untilQuiet(page);
    result.afterHistory = { ...(await measureDrag(page, cdp, rect, opts.moves)), historyMoves: moves, historyFrames: (await glCounts(page)).frames - frames0 };
  }
  if (errors.length) console.warn(`  ${target.name}: console errors: ${errors.join(' | ')}`);
  await page.close();
  return result;
}

/**
 * One cold load of `url` in a fresh browser with an empty profile: the ms from navigation to
 * the first frame, and to the end of each phase before it (the pages' performance marks).
 */
async function coldFirstFrame(url, size) {
  const { context, userDataDir } = await startChromium([], size);
  try {
    const page = await context.newPage();
    await page.goto(url);
    await page.waitForFunction(() => window.hypercam && window.hypercam.firstFrameMs !== null, null, { timeout: 60_000, polling: 20 });
    const rest = await page.evaluate(atRest, REST_QUIET_MS);
    const phases = await page.evaluate(() => {
      const mark = (name) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
      const wasm = /** @type {PerformanceResourceTiming | undefined} */ (performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm')));
      return {
        firstFrame: window.hypercam.firstFrameMs,
        // The phases: the page and its modules, the wasm fetched, compiled and instantiated
        // (init), eframe started (WebGL2 device, egui's renderer, the app's pipelines and
        // fonts), the first frame (egui's first pass, its paint, the browser presenting it).
        domInteractive: /** @type {PerformanceNavigationTiming} */ (performance.getEntriesByType('navigation')[0]).domInteractive,
        wasmFetched: wasm ? wasm.responseEnd : NaN,
        wasmReady: mark('hypercam:wasm-ready'),
        started: mark('hypercam:started'),
      };
    });
    return { ...phases, ...rest };
  } finally {
    await context.close().catch(() => {});
    rmSync(userDataDir, { recursive: true, force: true });
  }
}

/** A page is at rest when no frame came for this long. */
const REST_QUIET_MS = 1500;

/**
 * In the page, after its first frame: the time of the last frame of the start (the frames that
 * finish it: fonts, a layout pass egui asks again for), once `quietMs` passed without another,
 * and how many frames (`frames()`) the start took. Read each animation frame, which draws
 * nothing of the app's (a frame is the app's own, counted by `frames()`).
 * @param {number} quietMs
 * @returns {Promise<{ restMs: number, framesAtRest: number }>}
 */
function atRest(quietMs) {
  return new Promise((resolve) => {
    const h = window.hypercam;
    let frames = h.frames();
    let at = h.firstFrameMs;
    const tick = () => {
      const now = performance.now();
      if (h.frames() !== frames) {
        frames = h.frames();
        at = now;
      }
      if (now - at >= quietMs) resolve({ restMs: at, framesAtRest: frames });
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

// --- Run -------------------------------------------------------------------------------

buildBaseline();
const appServer = await serve({ root: opts.dist, port: 0 });
const baseServer = await serve({ root: BASELINE, port: 0 });
const lessons = lessonRegistry();
const allPages = [
  { name: 'free camera', key: 'free', url: `${appServer.url}` },
  ...lessons.map((l) => ({ name: l.name, key: l.name, url: `${appServer.url}#${l.state}` })),
];
const wanted = opts.pages === 'all' ? null : new Set(opts.pages.split(','));
const pages = wanted ? allPages.filter((p) => wanted.has(p.key)) : allPages;
if (wanted && pages.length !== wanted.size) {
  console.error(`bench-web: --pages names free or a lesson (${lessons.map((l) => l.name).join(', ')}), not ${[...wanted].filter((w) => !allPages.some((p) => p.key === w)).join(', ')}`);
  process.exit(2);
}
const baseline = { name: 'baseline', key: 'baseline', url: baseServer.url, baseline: true };

const f = (x, digits = 2) => (Number.isFinite(x) ? x.toFixed(digits) : '-');
const ratio = (x, base) => (Number.isFinite(x) && base > 0 ? `${(x / base).toFixed(2)}x` : base === 0 && x === 0 ? '=' : '-');
/** @type {Array<[string, string, number]>} a column's title, its figure, its decimals */
const COLUMNS = [
  ['frames/move', 'framesPerMove', 2],
  ['passes/move', 'passesPerMove', 2],
  ['script ms/frame', 'scriptMsPerFrame', 2],
  ['task ms/frame', 'taskMsPerFrame', 2],
  ['draws/frame', 'drawsPerFrame', 1],
  ['GL calls/frame', 'glCallsPerFrame', 0],
  ['upload KiB/frame', 'uploadKiBPerFrame', 1],
  ['app upload KiB', 'appUploadKiBPerFrame', 1],
  ['egui upload KiB', 'eguiUploadKiBPerFrame', 1],
  ['JS heap MiB', 'heapMiB', 1],
  ['idle frames', 'idleFrames', 0],
];
const printTable = (title, rows, base) => {
  console.log(`\n${title}`);
  const head = 'page'.padEnd(16) + COLUMNS.map(([name]) => name.padStart(20)).join('');
  console.log(head);
  for (const [name, r] of rows) {
    const cells = COLUMNS.map(([, key, d]) => {
      const v = r[key];
      const text = r === base ? f(v, d) : `${f(v, d)} (${ratio(v, base[key])})`;
      return text.padStart(20);
    });
    console.log(name.padEnd(16) + cells.join(''));
  }
};

const results = { sizes: [], firstFrame: [], transfer: null };
const t0 = Date.now();
try {
  for (const size of opts.drags === 'all' ? SIZES : []) {
    const label = `${size.width}x${size.height}`;
    console.log(`== ${label}: ${pages.length + 1} pages, ${opts.moves} moves each, ${opts.idleMs} ms idle`);
    const { context, userDataDir } = await startChromium([], size);
    await context.addInitScript(countGlFrames);
    try {
      const base = await measurePage(context, baseline, size);
      /** @type {Array<[string, any]>} */
      const rows = [['baseline', base]];
      for (const p of pages) {
        const history = p.key === 'free' && size === SIZES[0] ? opts.historyS : 0;
        rows.push([p.name, await measurePage(context, p, size, { history })]);
      }
      printTable(`${label}, per pointer move and per drag frame (ratio to the baseline):`, rows, base);
      const free = rows.find(([name]) => name === 'free camera')?.[1];
      if (free?.afterHistory) {
        const h = free.afterHistory;
        printTable(`${label}, the free camera after ${opts.historyS} s more of a fast drag (${h.historyMoves} moves, ${h.historyFrames} frames; the trail keeps its last 48 points), ratio to its first drag:`, [['first drag', free], ['after', h]], free);
      }
      results.sizes.push({ size: label, pages: Object.fromEntries(rows) });
    } finally {
      await context.close().catch(() => {});
      rmSync(userDataDir, { recursive: true, force: true });
    }
  }

  if (opts.firstFrame !== 'none') {
    const free = pages.filter((p) => p.key === 'free');
    const targets = opts.firstFrame === 'all' ? pages : free.length ? free : pages.slice(0, 1);
    for (const size of SIZES) {
      const label = `${size.width}x${size.height}`;
      console.log(`\n== first frame at ${label}: median of ${opts.loads} cold loads (fresh browser and profile each), alternating with the baseline`);
      /** @type {Map<any, any[]>} */
      const times = new Map([baseline, ...targets].map((t) => [t, []]));
      for (let i = 0; i < opts.loads; i++) {
        for (const t of [baseline, ...targets]) times.get(t).push(await coldFirstFrame(t.url, size));
      }
      const baseMedian = median(times.get(baseline).map((x) => x.firstFrame));
      const baseRest = median(times.get(baseline).map((x) => x.restMs));
      console.log(`  ${''.padEnd(14)} ${'first frame'.padStart(11)} ${''.padEnd(24)} ${''.padEnd(6)} ${'at rest'.padStart(8)} ${''.padEnd(6)} ${'frames'.padStart(6)}  phases, medians (ms from navigation): DOM ready, wasm fetched, wasm ready, started`);
      for (const [t, loads] of times) {
        const xs = loads.map((x) => x.firstFrame);
        const m = median(xs);
        const rest = median(loads.map((x) => x.restMs));
        const spread = `(min ${f(Math.min(...xs), 0)}, max ${f(Math.max(...xs), 0)})`;
        const phases = ['domInteractive', 'wasmFetched', 'wasmReady', 'started'].map((k) => f(median(loads.map((x) => x[k])), 0).padStart(6)).join('');
        const mine = (x, base) => (t === baseline ? '' : ratio(x, base)).padEnd(6);
        console.log(`  ${t.name.padEnd(14)} ${f(m, 0).padStart(8)} ms ${spread.padEnd(24)} ${mine(m, baseMedian)} ${f(rest, 0).padStart(5)} ms ${mine(rest, baseRest)} ${f(median(loads.map((x) => x.framesAtRest)), 0).padStart(6)} ${phases}`);
        results.firstFrame.push({ size: label, page: t.key, medianMs: m, restMedianMs: rest, loads });
      }
    }
  }
} finally {
  await appServer.close();
  await baseServer.close();
}

const table = sizes(opts.dist);
const transfer = table.total.brotli;
const lazy = table.lazy.brotli;
results.transfer = { brotliBytes: transfer, floorBytes: FLOOR_BYTES, ratio: transfer / FLOOR_BYTES, lazyBrotliBytes: lazy, lazyRatio: lazy / FLOOR_BYTES };
console.log(`\ntransfer of the first view: ${(transfer / 1024).toFixed(1)} KiB brotli (${transfer} bytes) = ${(transfer / FLOOR_BYTES).toFixed(3)}x the 1.66 MB floor`);
console.log(`the picture module, on first use: ${(lazy / 1024).toFixed(1)} KiB brotli (${lazy} bytes) = ${(lazy / FLOOR_BYTES).toFixed(3)}x the floor`);
const exercise = table.exercise.brotli;
results.transfer.exerciseBrotliBytes = exercise;
console.log(`the exercise module, with the first exercise: ${(exercise / 1024).toFixed(1)} KiB brotli (${exercise} bytes) = ${(exercise / FLOOR_BYTES).toFixed(3)}x the floor`);
const conventions = table.conventions.brotli;
results.transfer.conventionsBrotliBytes = conventions;
console.log(`the conventions module, with the view's first code: ${(conventions / 1024).toFixed(1)} KiB brotli (${conventions} bytes) = ${(conventions / FLOOR_BYTES).toFixed(3)}x the floor`);
console.log(`bench:web took ${((Date.now() - t0) / 1000).toFixed(0)} s`);
if (opts.json) writeFileSync(opts.json, JSON.stringify(results, null, 2));
