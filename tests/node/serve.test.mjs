// The static server (scripts/serve.mjs) without a browser: content types, precompressed
// copies by Accept-Encoding, caching headers, 404s and no way out of the root.
import assert from 'node:assert/strict';
import { request } from 'node:http';
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, utimesSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { acceptedEncodings, serve } from '../../scripts/serve.mjs';

let dir;
let server;

function get(path, headers = {}, method = 'GET') {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port: server.port, path, method, headers }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
    });
    req.on('error', reject);
    req.end();
  });
}

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'hypercam-serve-'));
  const root = join(dir, 'dist');
  mkdirSync(join(root, 'pkg'), { recursive: true });
  writeFileSync(join(dir, 'secret.txt'), 'outside the root');
  writeFileSync(join(root, 'index.html'), '<!doctype html><title>t</title>');
  writeFileSync(join(root, 'index.html.br'), 'BR-HTML');
  writeFileSync(join(root, 'index.html.gz'), 'GZ-HTML');
  writeFileSync(join(root, 'pkg', 'app_bg.wasm'), 'WASM');
  writeFileSync(join(root, 'pkg', 'app_bg.wasm.gz'), 'GZ-WASM');
  writeFileSync(join(root, 'style.css'), 'body{}');
  writeFileSync(join(root, 'style.css.br'), 'STALE');
  const old = new Date(Date.now() - 60_000);
  utimesSync(join(root, 'style.css.br'), old, old); // older than style.css: must not be served
  writeFileSync(join(root, 'pic.png'), 'PNG');
  // Links inside the root: one to a file outside it (not served), one to a file inside (served).
  symlinkSync(join(dir, 'secret.txt'), join(root, 'leak.txt'));
  symlinkSync(join(root, 'pic.png'), join(root, 'alias.png'));
  server = await serve({ root, port: 0 });
});

after(async () => {
  await server.close();
  rmSync(dir, { recursive: true, force: true });
});

test('listens on loopback and gives its port', () => {
  assert.ok(server.port > 0);
  assert.equal(server.url, `http://127.0.0.1:${server.port}/`);
});

test('index.html for /, with no-cache and the html type', async () => {
  const r = await get('/');
  assert.equal(r.status, 200);
  assert.equal(r.headers['content-type'], 'text/html; charset=utf-8');
  assert.equal(r.headers['cache-control'], 'no-cache');
  assert.equal(r.body.toString(), '<!doctype html><title>t</title>');
  assert.equal(r.headers['content-encoding'], undefined);
  assert.equal(r.headers['vary'], 'Accept-Encoding');
});

test('brotli preferred, then gzip, as Accept-Encoding allows', async () => {
  let r = await get('/index.html', { 'Accept-Encoding': 'gzip, deflate, br' });
  assert.equal(r.headers['content-encoding'], 'br');
  assert.equal(r.body.toString(), 'BR-HTML');
  assert.equal(r.headers['vary'], 'Accept-Encoding');
  r = await get('/index.html', { 'Accept-Encoding': 'gzip' });
  assert.equal(r.headers['content-encoding'], 'gzip');
  assert.equal(r.body.toString(), 'GZ-HTML');
  r = await get('/index.html', { 'Accept-Encoding': 'br;q=0, gzip;q=0.5' });
  assert.equal(r.headers['content-encoding'], 'gzip');
  r = await get('/index.html', { 'Accept-Encoding': 'identity' });
  assert.equal(r.headers['content-encoding'], undefined);
  assert.equal(r.body.toString(), '<!doctype html><title>t</title>');
});

test('wasm as application/wasm, gzip copy when that is all there is', async () => {
  const r = await get('/pkg/app_bg.wasm', { 'Accept-Encoding': 'br, gzip' });
  assert.equal(r.status, 200);
  assert.equal(r.headers['content-type'], 'application/wasm');
  assert.equal(r.headers['content-encoding'], 'gzip');
  assert.equal(r.headers['content-length'], String('GZ-WASM'.length));
});

test('a compressed copy older than its file is not served', async () => {
  const r = await get('/style.css', { 'Accept-Encoding': 'br' });
  assert.equal(r.headers['content-type'], 'text/css; charset=utf-8');
  assert.equal(r.headers['content-encoding'], undefined);
  assert.equal(r.body.toString(), 'body{}');
});

test('ETag revalidation answers 304', async () => {
  const first = await get('/pic.png');
  assert.equal(first.headers['content-type'], 'image/png');
  assert.ok(first.headers['etag']);
  const again = await get('/pic.png', { 'If-None-Match': first.headers['etag'] });
  assert.equal(again.status, 304);
  assert.equal(again.body.length, 0);
});

test('HEAD has the headers and no body', async () => {
  const r = await get('/index.html', {}, 'HEAD');
  assert.equal(r.status, 200);
  assert.equal(r.body.length, 0);
  assert.equal(r.headers['content-length'], String('<!doctype html><title>t</title>'.length));
});

test('404 for missing files, directories and anything outside the root', async () => {
  for (const path of ['/nope.js', '/pkg', '/pkg/', '/../secret.txt', '/%2e%2e/secret.txt', '/pkg/%2e%2e/%2e%2e/secret.txt', '/..%2fsecret.txt', '/%00', '/%zz', '/..\\secret.txt', 'secret.txt']) {
    const r = await get(path);
    // (a request target without a leading slash is refused by node's parser: 400)
    assert.equal(r.status, path.startsWith('/') ? 404 : 400, path);
    assert.ok(!r.body.toString().includes('outside the root'), path);
  }
});

test('other methods are refused', async () => {
  const r = await get('/index.html', {}, 'POST');
  assert.equal(r.status, 405);
});

test('Accept-Encoding parsing', () => {
  assert.deepEqual([...acceptedEncodings('gzip, deflate, br')].sort(), ['br', 'deflate', 'gzip']);
  assert.deepEqual([...acceptedEncodings('br;q=0')], []);
  assert.deepEqual([...acceptedEncodings('*')].sort(), ['*', 'br', 'gzip']);
  assert.deepEqual([...acceptedEncodings(undefined)], []);
});

test('a symlink inside the root to a file outside it is not served; one to a file inside is', async () => {
  const leak = await get('/leak.txt');
  assert.equal(leak.status, 404);
  assert.ok(!leak.body.toString().includes('outside the root'));
  const alias = await get('/alias.png');
  assert.equal(alias.status, 200);
  assert.equal(alias.body.toString(), 'PNG');
});
