// Servers and a browser for the end-to-end tests, each on a free 127.0.0.1 port.
// - startServer({oracleDir}): the project's own web/serve.mjs (so it is tested too); E2E_PKG_DIR serves /pkg/
//   from another folder (a wasm package built elsewhere), `oracleDir` the oracle maps from another folder.
// - serveFolder(dir): a plain static server of one folder and nothing else, as a static host would serve it.
// - launchBrowser(): Debian's Chromium through playwright-core (never a downloaded browser).
// - animationFps(page): the demo's frame rate while a pick animates.

import { spawn } from 'node:child_process';
import { createServer } from 'node:http';
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = resolve(fileURLToPath(new URL('../..', import.meta.url)));

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.wasm': 'application/wasm', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.ts': 'text/plain; charset=utf-8',
};

export function freePort() {
  return new Promise((res, rej) => {
    const s = createServer();
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => res(port)); });
    s.on('error', rej);
  });
}

/** Serves `dir` at / (index.html for folders), nothing else. Returns {url, page, stop}. */
export function serveFolder(dir) {
  const base = resolve(dir);
  const server = createServer((req, res) => {
    let file = normalize(join(base, decodeURIComponent(new URL(req.url, 'http://x').pathname)));
    if (file !== base && !file.startsWith(base + sep)) { res.writeHead(403).end('forbidden'); return; }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file) || !statSync(file).isFile()) { res.writeHead(404).end('not found'); return; }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] || 'application/octet-stream', 'cache-control': 'no-store' });
    createReadStream(file).pipe(res);
  });
  return new Promise((res) => server.listen(0, '127.0.0.1', () => {
    const url = `http://127.0.0.1:${server.address().port}`;
    res({ url, page: `${url}/`, stop: () => new Promise((r) => server.close(() => r())) });
  }));
}

/** Polls `url` until it answers 200, for at most `ms`; `alive()` false stops early (the server died). */
export async function waitFor(url, ms, alive = () => true) {
  const end = Date.now() + ms;
  while (Date.now() < end && alive()) {
    try { const r = await fetch(url); if (r.ok) return; } catch { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`server at ${url} did not answer within ${ms} ms`);
}

/** web/serve.mjs on a free port (`oracleDir`: the folder it serves as data/oracle/). Returns {url, page, stop}. */
export async function startServer({ oracleDir } = {}) {
  const pkgArgs = process.env.E2E_PKG_DIR ? ['--pkg', resolve(process.env.E2E_PKG_DIR)] : [];
  if (oracleDir) pkgArgs.push('--oracle', resolve(oracleDir));
  const port = await freePort();
  const child = spawn(process.execPath, [join(ROOT, 'web', 'serve.mjs'), '--port', String(port), ...pkgArgs], {
    cwd: ROOT, stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  child.stdout.on('data', (d) => { log += d; });
  child.stderr.on('data', (d) => { log += d; });
  const url = `http://127.0.0.1:${port}`;
  try {
    await waitFor(`${url}/`, 10000, () => child.exitCode === null);
  } catch (e) {
    child.kill();
    throw new Error(`${e.message}; web/serve.mjs said: ${log}`);
  }
  return { url, page: `${url}/`, stop: () => new Promise((r) => { child.once('exit', () => r()); child.kill(); }) };
}

const LAUNCH = {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  // Without the background-networking flags Chromium keeps trying hosts that a closed network refuses.
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
};

/** Headless Chromium; playwright-core comes from web/node_modules (the demo's dev dependency). */
export function launchBrowser() {
  const { chromium } = createRequire(join(ROOT, 'web', 'package.json'))('playwright-core');
  return chromium.launch(LAUNCH);
}

/**
 * Opens `url` in a new context and waits until the page is interactive or says why it cannot be. Returns
 * {context, page, errors, wall, loadError}: `errors` collects console errors, uncaught exceptions, failed and
 * HTTP >= 400 requests, and any request that leaves `origin` (the page must work offline). `cores` makes the
 * page see that many cores (navigator.hardwareConcurrency), for its worker pool.
 */
export async function openDemo(browser, url, { viewport = { width: 1400, height: 1000 }, timeoutMs = 30000, cores } = {}) {
  const origin = new URL(url).origin;
  const context = await browser.newContext({ viewport });
  if (cores !== undefined) {
    await context.addInitScript((n) => Object.defineProperty(Navigator.prototype, 'hardwareConcurrency', { get: () => n }), cores);
  }
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')) errors.push(`external request: ${u}`);
  });
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => { if (r.status() >= 400) errors.push(`HTTP ${r.status()}: ${r.url()}`); });
  const t0 = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => window.__demo && (window.__demo.ready || window.__demo.loadError), null, { timeout: timeoutMs });
  const wall = Date.now() - t0;
  const loadError = await page.evaluate(() => window.__demo.loadError);
  return { context, page, errors, wall, loadError };
}

/**
 * Frames per second while the demo's current pick animates: a requestAnimationFrame counter in the page that
 * runs until the animation is over (at least 300 ms, at most 20 s). Returns {fps, ms, scene}: `scene` is the
 * 3D view's own count of the frames it drew per second.
 */
export function animationFps(page) {
  return page.evaluate(() => new Promise((res) => {
    let n = 0;
    const t0 = performance.now();
    const f = () => {
      n += 1;
      const ms = performance.now() - t0;
      if ((window.__demo.animating() || ms < 300) && ms < 20000) requestAnimationFrame(f);
      else res({ fps: (n * 1000) / ms, ms, scene: window.__demo.fps() });
    };
    requestAnimationFrame(f);
  }));
}
