// @ts-check
// The exercises against the field's own library: scipy's rotations and numpy's matrices compute
// every rotation kind's answer from the givens `hypercam inspect` reports, and `hypercam check`
// must mark scipy's answer right (tests/oracles/scipy_exercises.py). `hypercam conventions`
// against the same: every system's matrix, quaternion, Euler angles and camera centre
// (tests/oracles/scipy_conventions.py). Python, scipy and numpy are
// the tests' only: .ci/run installs them pinned (tests/oracles/requirements.txt).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { CLI, ROOT } from '../paths.mjs';

const PYTHON = process.env.PYTHON || 'python3';
const SEEDS = '200';

test('every rotation kind agrees with scipy and the NDC kind with numpy, and their answers are marked right', () => {
  assert.ok(existsSync(CLI), `${CLI} is missing: npm run build makes it`);
  const run = spawnSync(PYTHON, [join(ROOT, 'tests', 'oracles', 'scipy_exercises.py'), CLI, SEEDS], { encoding: 'utf8' });
  assert.equal(run.error, undefined, `${PYTHON} could not be run: ${run.error}`);
  assert.ok(
    !/No module named/.test(run.stderr),
    `the oracles need scipy and numpy: ${PYTHON} -m pip install -r tests/oracles/requirements.txt\n${run.stderr}`,
  );
  assert.equal(run.status, 0, run.stdout + run.stderr);
  // One line per kind, each over every seed: a run that checked nothing cannot pass.
  const lines = run.stdout.trim().split('\n');
  assert.deepEqual(
    lines.map((l) => l.split(':')[0]),
    ['reach', 'quat', 'euler', 'matrix', 'axisangle', 'product', 'slerp', 'ndc'],
  );
  for (const l of lines) assert.match(l, /: (\d+) seeds agree/, l);
  assert.ok(lines.every((l) => Number(/: (\d+) seeds/.exec(l)?.[1]) >= 190), run.stdout);
});

test('every system of hypercam conventions agrees with scipy and numpy, over the key states and random cameras', () => {
  assert.ok(existsSync(CLI), `${CLI} is missing: npm run build makes it`);
  const run = spawnSync(PYTHON, [join(ROOT, 'tests', 'oracles', 'scipy_conventions.py'), CLI, '60'], { encoding: 'utf8' });
  assert.equal(run.error, undefined, `${PYTHON} could not be run: ${run.error}`);
  assert.ok(!/No module named/.test(run.stderr), `the oracles need scipy and numpy: ${PYTHON} -m pip install -r tests/oracles/requirements.txt\n${run.stderr}`);
  assert.equal(run.status, 0, run.stdout + run.stderr);
  // One line per system, each over every state: a run that checked nothing cannot pass.
  const lines = run.stdout.trim().split('\n');
  const systems = JSON.parse(spawnSync(CLI, ['conventions', ''], { encoding: 'utf8' }).stdout).conventions.map((c) => c.name);
  assert.deepEqual(lines.map((l) => l.split(':')[0]), systems);
  assert.equal(systems.length, 24);
  for (const l of lines) assert.ok(Number(/: (\d+) states agree/.exec(l)?.[1]) >= 80, l);
});

test('every snippet of hypercam conventions that can run here prints its entry: scipy, transforms3d, OpenCV, pycolmap, numpy, mathutils, three.js, Eigen and glam', () => {
  assert.ok(existsSync(CLI), `${CLI} is missing: npm run build makes it`);
  const run = spawnSync(PYTHON, [join(ROOT, 'tests', 'oracles', 'snippets.py'), CLI, ROOT, '10'], { encoding: 'utf8', maxBuffer: 1 << 26 });
  assert.equal(run.error, undefined, `${PYTHON} could not be run: ${run.error}`);
  assert.ok(!/No module named/.test(run.stderr), `the snippets need their libraries: ${PYTHON} -m pip install -r tests/oracles/requirements.txt\n${run.stderr}`);
  assert.equal(run.status, 0, run.stdout + run.stderr);
  const ran = run.stdout.trim().split('\n').map((l) => l.split(':')[0]);
  const always = ['colmap', 'eigen', 'glam', 'gltf', 'jpl', 'nerf', 'opencv', 'opengl', 'opengl_view', 'scipy', 'threejs', 'transforms3d'];
  // Blender's two run wherever mathutils could be built (.ci/run builds it); else the run says so.
  const blender = /skipped: mathutils/.test(run.stderr) ? [] : ['blender_camera', 'mathutils'];
  assert.deepEqual(ran, [...always, ...blender].sort(), run.stdout + run.stderr);
  for (const l of run.stdout.trim().split('\n')) assert.ok(Number(/: (\d+) states agree/.exec(l)?.[1]) >= 30, l);
});

test('"which convention is this?" finds each library\'s system in what the library itself prints (a matrix, Euler angles, a COLMAP line), and says none otherwise', () => {
  assert.ok(existsSync(CLI), `${CLI} is missing: npm run build makes it`);
  const run = spawnSync(PYTHON, [join(ROOT, 'tests', 'oracles', 'which.py'), CLI, ROOT, '20'], { encoding: 'utf8' });
  assert.equal(run.error, undefined, `${PYTHON} could not be run: ${run.error}`);
  assert.ok(!/No module named/.test(run.stderr), `it needs scipy and transforms3d: ${PYTHON} -m pip install -r tests/oracles/requirements.txt\n${run.stderr}`);
  assert.equal(run.status, 0, run.stdout + run.stderr);
  const lines = run.stdout.trim().split('\n');
  const libraries = ['colmap line', 'jpl', ...(/skipped: mathutils/.test(run.stderr) ? [] : ['mathutils', 'mathutils euler']), 'none', 'scipy', 'threejs', 'threejs euler', 'transforms3d', 'transforms3d euler'];
  assert.deepEqual(lines.map((l) => l.split(':')[0]), libraries, run.stdout + run.stderr);
  for (const l of lines) assert.ok(Number(/: (\d+) pairs/.exec(l)?.[1]) >= (l.startsWith('none') ? 2 : 20), l);
});
