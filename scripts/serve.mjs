// @ts-check
// A small static file server for `dist/` (no dependencies), loopback only.
//
//   node scripts/serve.mjs [--port 8080] [--root dist] [--delay-wasm MS]
//   import { serve } from './serve.mjs'; const { port, url, close } = await serve({ root, port: 0 });
//
// `--delay-wasm MS` (`delayWasmMs`) holds every .wasm response back by MS milliseconds: the
// browser tests use it to check that an app arriving late still behaves (no focus taken).
// It serves the precompressed `NAME.br` / `NAME.gz` written by the build when the request's
// Accept-Encoding allows it (with Content-Encoding and Vary: Accept-Encoding), answers 404 for
// anything outside the root or missing, and sends ETags so `no-cache` costs a 304.
import { createServer } from 'node:http';
import { createReadStream, realpathSync, statSync } from 'node:fs';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const CONTENT_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.json': 'application/json; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.ico': 'image/x-icon',
};

/** The encodings the client accepts, from an Accept-Encoding header (q=0 means "not"). */
export function acceptedEncodings(header) {
  const ok = new Set();
  for (const part of String(header || '').split(',')) {
    const [name, ...params] = part.trim().toLowerCase().split(';');
    if (!name) continue;
    const q = params.map((p) => p.trim()).find((p) => p.startsWith('q='));
    if (q !== undefined && !(Number(q.slice(2)) > 0)) continue;
    ok.add(name);
  }
  if (ok.has('*')) {
    ok.add('br');
    ok.add('gzip');
  }
  return ok;
}

function fileStat(path) {
  try {
    const s = statSync(path);
    return s.isFile() ? s : null;
  } catch {
    return null;
  }
}

/**
 * Whether `path` really is inside `realRoot` once its symlinks are followed: a link inside
 * the served folder to a file outside it (`dist/x -> /etc/passwd`) is not served.
 */
function reallyInside(realRoot, path) {
  try {
    const real = realpathSync(path);
    return real === realRoot || real.startsWith(realRoot + sep);
  } catch {
    return false;
  }
}

/** Maps a request path to a file under `root`, or null (traversal, bad encoding, NUL). */
export function resolvePath(root, urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0') || decoded.includes('\\')) return null;
  if (decoded.endsWith('/')) decoded += 'index.html';
  const path = resolve(root, '.' + normalize('/' + decoded));
  if (path !== root && !path.startsWith(root + sep)) return null;
  return path;
}

function handler(root, log, delayWasmMs) {
  const realRoot = realpathSync(root);
  return (req, res) => {
    if (delayWasmMs > 0 && /\.wasm(?:$|[?#])/.test(req.url || '')) {
      const timer = setTimeout(() => respond(req, res), delayWasmMs);
      res.on('close', () => clearTimeout(timer));
      return;
    }
    respond(req, res);
  };
  function respond(req, res) {
    const send = (status, body, headers = {}) => {
      res.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', 'Content-Length': Buffer.byteLength(body), ...headers });
      res.end(req.method === 'HEAD' ? undefined : body);
      if (log) console.log(`${status} ${req.method} ${req.url}`);
    };
    if (req.method !== 'GET' && req.method !== 'HEAD') return send(405, 'method not allowed\n', { Allow: 'GET, HEAD' });
    const urlPath = (req.url || '/').split(/[?#]/, 1)[0];
    const path = urlPath.startsWith('/') ? resolvePath(root, urlPath) : null;
    const stat = path && reallyInside(realRoot, path) && fileStat(path);
    if (!stat) return send(404, 'not found\n');

    const ext = extname(path).toLowerCase();
    const headers = {
      'Content-Type': CONTENT_TYPES[ext] || 'application/octet-stream',
      'X-Content-Type-Options': 'nosniff',
      // File names carry no content hash, so every file is revalidated (a 304 is cheap).
      'Cache-Control': 'no-cache',
    };
    // Precompressed copies, if the client takes them and they are not older than the file.
    const accepted = acceptedEncodings(req.headers['accept-encoding']);
    let file = path;
    let size = stat.size;
    let tag = `${stat.size.toString(36)}-${Math.floor(stat.mtimeMs).toString(36)}`;
    let hasVariants = false;
    for (const [enc, suffix] of [['br', '.br'], ['gzip', '.gz']]) {
      const s = reallyInside(realRoot, path + suffix) && fileStat(path + suffix);
      if (!s || s.mtimeMs < stat.mtimeMs) continue;
      hasVariants = true;
      if (file === path && accepted.has(enc)) {
        file = path + suffix;
        size = s.size;
        headers['Content-Encoding'] = enc;
        tag += '-' + enc;
      }
    }
    if (hasVariants) headers['Vary'] = 'Accept-Encoding';
    headers['ETag'] = `"${tag}"`;
    if (req.headers['if-none-match'] === headers['ETag']) {
      res.writeHead(304, { ETag: headers['ETag'], 'Cache-Control': headers['Cache-Control'], ...(hasVariants ? { Vary: 'Accept-Encoding' } : {}) });
      res.end();
      if (log) console.log(`304 ${req.method} ${req.url}`);
      return;
    }
    headers['Content-Length'] = size;
    res.writeHead(200, headers);
    if (log) console.log(`200 ${req.method} ${req.url}${headers['Content-Encoding'] ? ' (' + headers['Content-Encoding'] + ')' : ''}`);
    if (req.method === 'HEAD') return res.end();
    createReadStream(file).on('error', () => res.destroy()).pipe(res);
  }
}

/**
 * Serves `root` on 127.0.0.1:`port` (0 picks a free port). Resolves to
 * `{ port, url, close }`; `close()` resolves when the server has stopped.
 * @param {{ root: string, port?: number, host?: string, log?: boolean, delayWasmMs?: number }} options
 * @returns {Promise<{ port: number, url: string, close: () => Promise<void> }>}
 */
export function serve({ root, port = 8080, host = '127.0.0.1', log = false, delayWasmMs = 0 }) {
  const absRoot = resolve(root);
  const server = createServer(handler(absRoot, log, delayWasmMs));
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(port, host, () => {
      const actual = /** @type {import('node:net').AddressInfo} */ (server.address()).port;
      ok({
        port: actual,
        url: `http://${host}:${actual}/`,
        close: () => /** @type {Promise<void>} */ (new Promise((done) => {
          server.close(() => done());
          server.closeAllConnections();
        })),
      });
    });
  });
}

function parseArgs(argv) {
  const opts = { port: 8080, root: join(fileURLToPath(new URL('..', import.meta.url)), 'dist'), log: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--port') opts.port = Number(argv[++i]);
    else if (a.startsWith('--port=')) opts.port = Number(a.slice(7));
    else if (a === '--root') opts.root = argv[++i];
    else if (a.startsWith('--root=')) opts.root = a.slice(7);
    else if (a === '--log') opts.log = true;
    else if (a === '--delay-wasm') opts.delayWasmMs = Number(argv[++i]);
    else if (a.startsWith('--delay-wasm=')) opts.delayWasmMs = Number(a.slice(13));
    else throw new Error(`serve.mjs: unknown argument ${a} (use --port N, --root DIR, --delay-wasm MS, --log)`);
  }
  if (!Number.isInteger(opts.port) || opts.port < 0 || opts.port > 65535) throw new Error('serve.mjs: --port takes 0..65535');
  if (opts.delayWasmMs !== undefined && !(opts.delayWasmMs >= 0)) throw new Error('serve.mjs: --delay-wasm takes a number of milliseconds');
  return opts;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const opts = parseArgs(process.argv.slice(2));
  const { url } = await serve(opts);
  console.log(`Serving ${opts.root} on ${url}`);
}
