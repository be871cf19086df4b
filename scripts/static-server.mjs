// The static server behind `npm start` and the browser tests: files under one root, nothing outside it, on
// 127.0.0.1. A request names a file by its decoded path; anything that resolves (through `..`, encoded separators
// or a symlink) outside the root is refused with 403, a malformed escape gets 400, and no request can stop the
// server. The Content-Security-Policy the widgets promise to work under is sent unless `csp` is false.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

export const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.tgz': 'application/gzip',
};

/** Whether `file` is `root` or lies under it (compared with a separator, so "dist2" is not under "dist"). */
export function inside(root, file) {
  return file === root || file.startsWith(root.endsWith(path.sep) ? root : root + path.sep);
}

/** What a request target names: `{ file }` under the root, or `{ status }` (400 malformed, 403 outside). */
export function resolveRequest(root, target) {
  const raw = String(target ?? '').split(/[?#]/)[0];
  if (!raw.startsWith('/')) return { status: 400 };
  let decoded;
  try {
    decoded = decodeURIComponent(raw);
  } catch {
    return { status: 400 };
  }
  if (decoded.includes('\0')) return { status: 400 };
  const file = path.resolve(root, `.${path.sep}${decoded}`);
  if (!inside(root, file)) return { status: 403 };
  return { file };
}

/** The file to send for a resolved path (a folder's index.html), or a status; symlinks must stay inside too. */
function locate(realRoot, file) {
  let real;
  try {
    real = fs.realpathSync(file);
  } catch {
    return { status: 404 };
  }
  if (!inside(realRoot, real)) return { status: 403 };
  const stat = fs.statSync(real);
  if (stat.isDirectory()) return locate(realRoot, path.join(real, 'index.html'));
  return stat.isFile() ? { file: real } : { status: 404 };
}

const TEXT = { 400: 'bad request', 403: 'forbidden', 404: 'not found', 405: 'method not allowed', 500: 'server error' };

/** How long a connection may idle, send its headers, or take for its whole request (issue 35.7: idle and
 * slow-header sockets stayed open for minutes, and enough of them starved real requests). */
export const TIMEOUTS = { idleMs: 15_000, headersMs: 10_000, requestMs: 30_000, keepAliveMs: 5_000 };
/** The most connections held at once; more are closed as they arrive. */
export const MAX_CONNECTIONS = 512;

/** An http.Server for `root` (not yet listening). */
export function createStaticServer(root, { csp = true, timeouts = TIMEOUTS } = {}) {
  const base = path.resolve(root);
  const realRoot = fs.realpathSync(base);
  const fail = (res, status) => {
    const body = TEXT[status] ?? 'error';
    const headers = { 'content-type': 'text/plain; charset=utf-8', 'content-length': Buffer.byteLength(body), 'x-content-type-options': 'nosniff' };
    if (status === 405) headers.allow = 'GET, HEAD';
    if (!res.headersSent) res.writeHead(status, headers);
    res.end(body);
  };
  const server = http.createServer((req, res) => {
    try {
      if (req.method !== 'GET' && req.method !== 'HEAD') return fail(res, 405);
      const named = resolveRequest(base, req.url);
      if (named.status) return fail(res, named.status);
      const found = locate(realRoot, named.file);
      if (found.status) return fail(res, found.status);
      const headers = { 'content-type': TYPES[path.extname(found.file)] || 'application/octet-stream', 'cache-control': 'no-cache',
        'x-content-type-options': 'nosniff' };
      if (csp) headers['content-security-policy'] = CSP;
      fs.readFile(found.file, (err, body) => {
        if (err) return fail(res, 404);
        headers['content-length'] = body.length;
        res.writeHead(200, headers).end(req.method === 'HEAD' ? undefined : body);
      });
    } catch {
      fail(res, 500);
    }
  });
  server.on('clientError', (_err, socket) => {
    if (socket.writable) socket.end('HTTP/1.1 400 Bad Request\r\nConnection: close\r\n\r\n');
  });
  server.headersTimeout = timeouts.headersMs;
  server.requestTimeout = timeouts.requestMs;
  server.keepAliveTimeout = timeouts.keepAliveMs;
  server.maxConnections = MAX_CONNECTIONS;
  server.on('connection', (socket) => socket.setTimeout(timeouts.idleMs, () => socket.destroy()));
  return server;
}
