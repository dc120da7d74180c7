// The demo page beside an earlier version of itself, in one run: time to interactive, frames per second during
// a pick animation, and the Prior vs Marginal check's time, each version in turn on the same wasm package
// (pkg/), so the figures compare the page's JavaScript and nothing else.
// Usage: node scripts/bench-demo.mjs [--base REV] [--runs N] [--cores N] [--objects ruler,helicopter,mug] [--seed 1]
//        node scripts/bench-demo.mjs --table1 [--seed 1] [--cli target/release/grasp-bandit] [--cores N]
//   --base   the git revision whose web/ is the baseline (default main)
//   --runs   pages opened per version (default 5); the versions alternate, so load changes hit both alike
//   --cores  also measure this version with navigator.hardwareConcurrency = N (its worker pool's size follows)
//   --seed   the session seed set in both versions before the runs (their defaults may differ)
// The time to interactive is the page's own mark (window.__demo.ttiFromNavigation_ms: the wasm core loaded, the
// catalog drawn and the first object scanned, from navigation start); the tests do not time it.
// With --table1: the page's time to interactive, then the Table 1 view's time for all 30 objects in this checkout's page (from the click on "Run
// Table 1" to the last row, with the number of workers it ran on), and `grasp-bandit table1 --seed N` natively
// (the CLI given, default target/release/grasp-bandit, all cores) in the same run, and their ratio; the rows of
// both are compared.
// Needs pkg/ (scripts/build-pkg.sh) and web/node_modules (npm ci in web/). Prints medians and every sample.

import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { animationFps, freePort, launchBrowser, openDemo, waitFor, ROOT } from '../tests/e2e/server.mjs';

const { values: opt } = parseArgs({
  options: { base: { type: 'string', default: 'main' }, runs: { type: 'string', default: '5' }, cores: { type: 'string' },
    objects: { type: 'string', default: 'ruler,helicopter,mug' }, seed: { type: 'string', default: '1' },
    table1: { type: 'boolean' }, cli: { type: 'string', default: join(ROOT, 'target', 'release', 'grasp-bandit') } },
});
if (opt.table1) {
  await benchTable1();
  process.exit(0);
}
const runs = Number(opt.runs);
if (!Number.isInteger(runs) || runs < 1) throw new Error(`--runs must be a whole number >= 1, got ${opt.runs}`);
const objects = opt.objects.split(',');

/** web/ of `rev` in a temporary folder, with this checkout's node_modules. */
function checkoutWeb(rev) {
  const dir = mkdtempSync(join(tmpdir(), 'grasp-bandit-demo-base-'));
  execFileSync('sh', ['-c', `git -C "$1" archive "$2" web | tar -x -C "$3"`, 'sh', ROOT, rev, dir]);
  symlinkSync(join(ROOT, 'web', 'node_modules'), join(dir, 'web', 'node_modules'));
  return dir;
}

/** web/serve.mjs of checkout `root`, serving this checkout's pkg/. */
async function serve(root) {
  const port = await freePort();
  const child = spawn(process.execPath, [join(root, 'web', 'serve.mjs'), '--port', String(port), '--pkg', join(ROOT, 'pkg')], { stdio: 'ignore' });
  await waitFor(`http://127.0.0.1:${port}/`, 10000, () => child.exitCode === null);
  return { page: `http://127.0.0.1:${port}/`, stop: () => child.kill() };
}

/** One page: its time to interactive, the frame rate of one animated pick, and the check's time per object. */
async function measure(browser, url, cores) {
  const { context, page, loadError } = await openDemo(browser, url, { cores });
  if (loadError) throw new Error(`${url}: ${loadError}`);
  const out = { tti_ms: await page.evaluate(() => window.__demo.ttiFromNavigation_ms) };
  await page.selectOption('#speed', '1');
  await page.click('#btn-pick');
  await page.waitForFunction(() => window.__demo.picks >= 1);
  out.fps = (await animationFps(page)).fps;
  await page.selectOption('#speed', '0');
  const before = await page.evaluate(() => window.__demo.sessions);
  await page.$eval('#seed', (el, v) => { el.value = v; el.dispatchEvent(new Event('change')); }, opt.seed);
  await page.waitForFunction((n) => window.__demo.sessions > n, before);
  for (const id of objects) {
    const sessions = await page.evaluate(() => window.__demo.sessions);
    await page.click(`#object-grid button[data-id="${id}"]`);
    await page.waitForFunction((n) => window.__demo.sessions > n, sessions);
    await page.click('#btn-run');
    await page.waitForSelector('#result-panel:not([hidden])', { timeout: 240000 });
    await page.waitForFunction(() => !document.getElementById('btn-check').disabled);
    // In the page, from the click to the counts on the card.
    out[`check_${id}_ms`] = await page.evaluate(() => new Promise((res) => {
      const card = document.getElementById('check-card');
      card.dataset.done = '';
      const t0 = performance.now();
      new MutationObserver((_, obs) => {
        if (card.dataset.done === '1' && /\/ \d+/.test(card.textContent)) { obs.disconnect(); res(performance.now() - t0); }
      }).observe(card, { attributes: true, childList: true, subtree: true });
      document.getElementById('btn-check').click();
    }));
  }
  await context.close();
  return out;
}

const base = checkoutWeb(opt.base);
const versions = [[`base (${opt.base})`, await serve(base), undefined], ['this checkout', await serve(ROOT), undefined]];
if (opt.cores) versions.push([`this checkout, ${opt.cores} cores`, versions[1][1], Number(opt.cores)]);
const browser = await launchBrowser();
const samples = new Map(versions.map(([name]) => [name, []]));
try {
  for (let i = 0; i < runs; i++) {
    for (const [name, server, cores] of versions) samples.get(name).push(await measure(browser, server.page, cores));
  }
} finally {
  await browser.close();
  for (const [, server] of versions) server.stop();
  rmSync(base, { recursive: true, force: true });
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const keys = Object.keys(samples.get(versions[0][0])[0]);
const baseMedians = Object.fromEntries(keys.map((k) => [k, median(samples.get(versions[0][0]).map((s) => s[k]))]));
for (const [name] of versions) {
  console.log(`${name}:`);
  for (const k of keys) {
    const xs = samples.get(name).map((s) => s[k]);
    const m = median(xs);
    console.log(`  ${k.padEnd(22)} median ${m.toFixed(k === 'fps' ? 1 : 0).padStart(7)}  (x${(m / baseMedians[k]).toFixed(2)} of base)  ` +
      `samples ${xs.map((x) => x.toFixed(k === 'fps' ? 1 : 0)).join(', ')}`);
  }
}

/** The Table 1 view on all 30 objects against `grasp-bandit table1` natively, in one run (--table1). */
async function benchTable1() {
  const seed = opt.seed;
  const t0 = performance.now();
  const native = JSON.parse(execFileSync(opt.cli, ['table1', '--seed', seed, '--json'], { encoding: 'utf8', maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'ignore'] }));
  const nativeMs = performance.now() - t0;
  const server = await serve(ROOT);
  const browser = await launchBrowser();
  try {
    const cores = opt.cores ? Number(opt.cores) : undefined;
    const { context, page, loadError } = await openDemo(browser, server.page, { cores });
    if (loadError) throw new Error(loadError);
    const tti = await page.evaluate(() => window.__demo.ttiFromNavigation_ms);
    await page.click('#tab-table1');
    await page.fill('#t1-seed', seed);
    await page.dispatchEvent('#t1-seed', 'change');
    const t1 = Date.now();
    await page.click('#btn-t1-run');
    await page.waitForFunction(() => window.__demo.table1 && !window.__demo.state.table1.running, null, { timeout: 3600000 });
    const wall = Date.now() - t1;
    const { ms, workers, done } = await page.evaluate(() => window.__demo.table1);
    const report = await page.evaluate(() => window.__demo.state.table1.report);
    const same = JSON.stringify(report.objects) === JSON.stringify(native.objects);
    await context.close();
    console.log(`Table 1, seed ${seed}, ${done} objects (the page interactive ${(tti / 1000).toFixed(2)} s after navigation start):`);
    console.log(`  the page's Table 1 view: ${(ms / 1000).toFixed(1)} s (${(wall / 1000).toFixed(1)} s click to last row) on ${workers} workers`);
    console.log(`  grasp-bandit table1 --seed ${seed} natively: ${(nativeMs / 1000).toFixed(1)} s`);
    console.log(`  ratio page / native: x${(ms / nativeMs).toFixed(2)}; rows ${same ? 'identical' : 'DIFFER'}`);
    if (!same) process.exitCode = 1;
  } finally {
    await browser.close();
    server.stop();
  }
}
