// @ts-check
// Where the tests find the project: its root, the built site and the CLI the build makes. Shared
// by the browser tests (through support/helpers.mjs) and the node-only tests (tests/node/).
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const DIST = join(ROOT, 'dist');
/** The CLI that `npm run build` makes: the tests compare the page with it. */
export const CLI = join(ROOT, 'target', 'release', 'hypercam');
