// @ts-check
// `npm start`: build the site into dist/ (installing what a fresh clone lacks, skipping what
// is up to date) and serve it on http://127.0.0.1:8080 (`npm start -- --port N`); the example
// reveal.js deck is at /deck/.
import { build, DIST } from './build.mjs';
import { serve } from './serve.mjs';

let port = 8080;
const args = process.argv.slice(2);
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--port') port = Number(args[++i]);
  else if (args[i].startsWith('--port=')) port = Number(args[i].slice(7));
  else {
    console.error(`start: unknown argument ${args[i]} (use --port N)`);
    process.exit(2);
  }
}

try {
  await build();
} catch (e) {
  console.error(`start: ${e.message}`);
  process.exit(1);
}
const { url } = await serve({ root: DIST, port });
console.log(`\nHypercam is served on ${url}  (the example deck: ${url}deck/; Ctrl+C stops)`);
