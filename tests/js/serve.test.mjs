// The dev server (scripts/static-server.mjs) against the requests that broke it and a few thousand random ones:
// nothing outside its root is ever served, a malformed request gets 400, and it still answers `/` afterwards.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { CSP, createStaticServer } from '../../scripts/static-server.mjs';

const top = fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-serve-'));
const root = path.join(top, 'dist');
const SECRET = 'sibling secret';
let server;
let base;

before(async () => {
  fs.mkdirSync(path.join(root, 'sub'), { recursive: true });
  fs.writeFileSync(path.join(root, 'index.html'), '<p>index</p>');
  fs.writeFileSync(path.join(root, 'sub', 'a.js'), 'export {};');
  fs.mkdirSync(path.join(top, 'dist2'));
  fs.writeFileSync(path.join(top, 'dist2', 'x'), SECRET);
  fs.writeFileSync(path.join(top, 'secret.txt'), SECRET);
  fs.symlinkSync(path.join(top, 'secret.txt'), path.join(root, 'link.txt'));
  fs.symlinkSync(path.join(top, 'dist2'), path.join(root, 'linkdir'));
  server = createStaticServer(root);
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${server.address().port}`;
});

after(() => {
  server.close();
  fs.rmSync(top, { recursive: true, force: true });
});

/** A raw GET of exactly `target` (fetch would normalise `..` away); resolves to { status, body }. */
function rawGet(target) {
  return new Promise((resolve) => {
    // Written without ending our side: a half-closed socket would be dropped before an asynchronous reply.
    const s = net.connect(server.address().port, "127.0.0.1", () => s.write(`GET ${target} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n`));
    let data = '';
    s.on('data', (d) => (data += d));
    s.on('error', () => resolve({ status: 0, body: '' }));
    s.on('close', () => resolve({ status: Number(/^HTTP\/1\.1 (\d+)/.exec(data)?.[1] ?? 0), body: data.split('\r\n\r\n').slice(1).join('\r\n\r\n') }));
  });
}

test('files under the root are served with the strict CSP', async () => {
  const r = await fetch(`${base}/`);
  assert.equal(r.status, 200);
  assert.equal(await r.text(), '<p>index</p>');
  assert.equal(r.headers.get('content-security-policy'), CSP);
  assert.equal((await fetch(`${base}/sub/a.js`)).headers.get('content-type'), 'text/javascript; charset=utf-8');
  assert.equal((await fetch(`${base}/nope.js`)).status, 404);
});

test('every way out of the root is refused', async () => {
  for (const t of ['/../dist2/x', '/..%2Fdist2/x', '/%2e%2e/dist2/x', '/%2E%2E%2Fdist2%2Fx', '/sub/../../dist2/x',
    '/..\\dist2\\x', '/%2e%2e%5cdist2%5cx', '/../secret.txt', '/link.txt', '/linkdir/x', '/%00index.html']) {
    const r = await rawGet(t);
    assert.ok([400, 403, 404].includes(r.status), `${t}: status ${r.status}`);
    assert.ok(!r.body.includes(SECRET), `${t} leaked the sibling file`);
  }
});

test('a malformed escape gets 400 and the server keeps serving', async () => {
  assert.equal((await rawGet('/%E0%A4%A')).status, 400);
  assert.equal((await rawGet('/%')).status, 400);
  assert.equal((await fetch(`${base}/`)).status, 200);
});

test('a few thousand random request paths: none leaks, none stops the server', async () => {
  let seed = 20261215;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
  const pieces = ['..', '.', '%2e', '%2E%2e', '%2f', '%2F', '%5c', '/', '\\', 'dist2', 'x', 'sub', 'a.js', '%', '%E0%A4%A', '%00', '~', 'index.html', 'link.txt', 'linkdir', '%ff', '?q=1', '#h', '//', ' '];
  const counts = {};
  for (let k = 0; k < 2500; k++) {
    const n = 1 + Math.floor(rnd() * 7);
    let t = '/';
    for (let i = 0; i < n; i++) t += pieces[Math.floor(rnd() * pieces.length)];
    const r = await rawGet(t.replace(/ /g, '%20'));
    counts[r.status] = (counts[r.status] ?? 0) + 1;
    assert.ok(!r.body.includes(SECRET), `${t} leaked`);
  }
  assert.equal((await fetch(`${base}/`)).status, 200, 'still answers / after the fuzz');
  assert.ok(Object.keys(counts).every((s) => ['200', '400', '403', '404'].includes(s)), JSON.stringify(counts));
});

// Issue 35.7: headers a careful server sends, and sockets that idle or dribble their headers are closed.
test('nosniff, Content-Length and Allow on 405', async () => {
  const r = await fetch(`${base}/`);
  assert.equal(r.headers.get('x-content-type-options'), 'nosniff');
  assert.equal(r.headers.get('content-length'), String('<p>index</p>'.length));
  const post = await fetch(`${base}/`, { method: 'POST' });
  assert.equal(post.status, 405);
  assert.equal(post.headers.get('allow'), 'GET, HEAD');
});

test('an idle socket and one that never finishes its headers are closed by the server', async () => {
  // The same server with short limits, so the test takes a second.
  const fast = createStaticServer(root, { timeouts: { idleMs: 300, headersMs: 300, requestMs: 600, keepAliveMs: 300 } });
  await new Promise((r) => fast.listen(0, '127.0.0.1', r));
  const port = fast.address().port;
  const closedAfter = (send) => new Promise((resolve) => {
    const t0 = Date.now();
    const s = net.connect(port, '127.0.0.1', () => send(s));
    s.on('error', () => {});
    s.on('close', () => resolve(Date.now() - t0));
  });
  const idle = await closedAfter(() => {});
  const slow = await closedAfter((s) => s.write('GET / HTTP/1.1\r\nHost: x\r\n'));
  fast.close();
  assert.ok(idle < 3000 && slow < 3000, `closed after ${idle} ms (idle) and ${slow} ms (slow headers)`);
});
