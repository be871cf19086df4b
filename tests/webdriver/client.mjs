// A small W3C WebDriver client over fetch (https://www.w3.org/TR/webdriver2/): just what the reader checks need, so
// Firefox (geckodriver) and WebKitGTK (WebKitWebDriver) are driven without a browser-specific library.
import { spawn } from 'node:child_process';
import net from 'node:net';

/** A free TCP port on 127.0.0.1. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
    s.on('error', reject);
  });
}

/** Starts a driver process (with `env` added to ours) and waits until its /status says ready; resolves to
 * { url, stop }. */
export async function startDriver(cmd, args, env = {}) {
  const port = await freePort();
  const p = spawn(cmd, args(port), { stdio: ['ignore', 'ignore', 'pipe'], detached: true, env: { ...process.env, ...env } });
  let stderr = '';
  p.stderr.on('data', (d) => (stderr += d));
  const url = `http://127.0.0.1:${port}`;
  for (let i = 0; i < 200; i++) {
    try {
      const r = await fetch(`${url}/status`);
      if (r.ok && (await r.json()).value?.ready !== false) {
        return { url, stop: () => { try { process.kill(-p.pid, 'SIGTERM'); } catch { /* gone */ } } };
      }
    } catch { /* not up yet */ }
    if (p.exitCode != null) throw new Error(`${cmd} exited ${p.exitCode}: ${stderr.slice(-400)}`);
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`${cmd} did not start: ${stderr.slice(-400)}`);
}

/** One WebDriver session. */
export class Session {
  constructor(driver, id) {
    this.driver = driver;
    this.id = id;
  }

  static async create(driver, capabilities) {
    const r = await call(driver, 'POST', '/session', { capabilities: { alwaysMatch: capabilities } });
    return new Session(driver, r.sessionId);
  }

  cmd(method, path, body) {
    return call(this.driver, method, `/session/${this.id}${path}`, body);
  }

  go(url) {
    return this.cmd('POST', '/url', { url });
  }

  /** Runs a function body in the page with `args`; its return value comes back. */
  run(body, ...args) {
    return this.cmd('POST', '/execute/sync', { script: body, args });
  }

  /** Runs an async function body (it may `await`); its resolved value comes back. */
  runAsync(body, ...args) {
    const script = `const done = arguments[arguments.length - 1]; (async (...args) => { ${body} })(...Array.prototype.slice.call(arguments, 0, -1)).then((v) => done({ ok: v }), (e) => done({ error: String(e && e.stack || e) }));`;
    return this.cmd('POST', '/execute/async', { script, args }).then((r) => {
      if (r && r.error) throw new Error(r.error);
      return r?.ok;
    });
  }

  /** A mouse drag along viewport points [[x, y], …]. */
  drag(points) {
    const [first, ...rest] = points;
    const moves = rest.map(([x, y]) => ({ type: 'pointerMove', duration: 16, origin: 'viewport', x: Math.round(x), y: Math.round(y) }));
    return this.cmd('POST', '/actions', {
      actions: [{ type: 'pointer', id: 'mouse', parameters: { pointerType: 'mouse' }, actions: [
        { type: 'pointerMove', duration: 0, origin: 'viewport', x: Math.round(first[0]), y: Math.round(first[1]) },
        { type: 'pointerDown', button: 0 }, ...moves, { type: 'pointerUp', button: 0 }] }],
    }).then(() => this.cmd('DELETE', '/actions'));
  }

  /** Moves the mouse to a viewport point, no button pressed (a hover). */
  hover(x, y) {
    return this.cmd('POST', '/actions', {
      actions: [{ type: 'pointer', id: 'mouse', parameters: { pointerType: 'mouse' }, actions: [
        { type: 'pointerMove', duration: 16, origin: 'viewport', x: Math.round(x), y: Math.round(y) }] }],
    }).then(() => this.cmd('DELETE', '/actions'));
  }

  /** Presses keys (WebDriver key codes, e.g. '\uE014' for ArrowRight) on whatever has focus. */
  keys(...codes) {
    const actions = codes.flatMap((value) => [{ type: 'keyDown', value }, { type: 'keyUp', value }]);
    return this.cmd('POST', '/actions', { actions: [{ type: 'key', id: 'keyboard', actions }] }).then(() => this.cmd('DELETE', '/actions'));
  }

  screenshot() {
    return this.cmd('GET', '/screenshot').then((b64) => Buffer.from(b64, 'base64'));
  }

  close() {
    return call(this.driver, 'DELETE', `/session/${this.id}`).catch(() => {});
  }
}

async function call(driver, method, path, body) {
  const r = await fetch(`${driver.url}${path}`, {
    method,
    headers: body ? { 'content-type': 'application/json' } : {},
    body: body ? JSON.stringify(body) : undefined,
  });
  const json = await r.json().catch(() => ({}));
  if (!r.ok || json.value?.error) {
    throw new Error(`${method} ${path}: ${json.value?.error ?? r.status}: ${String(json.value?.message ?? '').slice(0, 400)}`);
  }
  return json.value;
}

/** The W3C key code of ArrowRight and friends. */
export const KEY = { ArrowLeft: '\uE012', ArrowUp: '\uE013', ArrowRight: '\uE014', ArrowDown: '\uE015', Shift: '\uE008' };
