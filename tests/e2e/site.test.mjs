// `make site` (scripts/site.mjs): the demo as a static folder, served alone by a plain static server (as a
// GitHub Pages branch would serve it), becomes interactive; and with three.js or the wasm package missing the
// page says so in words, with the command that fixes it, instead of hanging.
// Needs pkg/ (scripts/build-pkg.sh) and web/node_modules, as the rest of the e2e tests do.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { serveFolder, launchBrowser, openDemo, ROOT } from './server.mjs';
import { oracleIndex } from '../../web/oracle-index.mjs';

let browser, dir;
/** How many maps data/oracle/ holds: the site must list and serve every one. */
const MAPS = oracleIndex(join(ROOT, 'data', 'oracle')).maps.length;

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'grasp-bandit-site-'));
  execFileSync(process.execPath, [join(ROOT, 'scripts', 'site.mjs'), '--out', dir], { stdio: 'inherit' });
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/**
 * Serves `folder` alone, opens the page, returns what openDemo saw, the status line and how many oracle maps
 * the page found.
 */
async function visit(folder) {
  const server = await serveFolder(folder);
  try {
    const opened = await openDemo(browser, server.page);
    const status = await opened.page.textContent('#status');
    const maps = await opened.page.evaluate(() => window.__demo.state?.oracle.index?.length);
    await opened.context.close();
    return { ...opened, status, maps };
  } finally {
    await server.stop();
  }
}

test('the static site, served alone, becomes interactive with no errors and nothing fetched elsewhere', async () => {
  const { loadError, errors, status, maps } = await visit(dir);
  assert.equal(loadError, undefined, `the site could not start: ${loadError}`);
  assert.deepEqual(errors, []);
  assert.match(status, /ready|IR readings/i);
  assert.equal(maps, MAPS, 'the site lists every oracle map of data/oracle/');
});

test('the site also works from a sub-folder of a host (as a project page is served)', async () => {
  const host = mkdtempSync(join(tmpdir(), 'grasp-bandit-host-'));
  try {
    execFileSync('cp', ['-r', dir, join(host, 'grasp-bandit')]);
    const server = await serveFolder(host);
    try {
      const opened = await openDemo(browser, `${server.url}/grasp-bandit/`);
      assert.equal(opened.loadError, undefined, `the site could not start under a sub-path: ${opened.loadError}`);
      // The oracle maps too are found relative to the page: the ruler's truth map loads.
      await opened.page.click('#btn-reveal');
      await opened.page.waitForSelector('#truth-panel[data-state="shown"]', { timeout: 30000 });
      assert.deepEqual(opened.errors, []);
      await opened.context.close();
    } finally {
      await server.stop();
    }
  } finally {
    rmSync(host, { recursive: true, force: true });
  }
});

for (const [what, remove, words] of [
  ['three.js', join('node_modules', 'three'), /three\.js.*make demo/s],
  ['the wasm package', 'pkg', /WebAssembly package.*make demo/s],
]) {
  test(`without ${what} the page says what is missing and how to fix it, and does not hang`, async () => {
    const broken = mkdtempSync(join(tmpdir(), 'grasp-bandit-broken-'));
    try {
      execFileSync('cp', ['-r', `${dir}/.`, broken]);
      rmSync(join(broken, remove), { recursive: true, force: true });
      const { loadError, status } = await visit(broken);
      assert.ok(loadError, 'the page must report that it cannot start');
      assert.match(status, words);
    } finally {
      rmSync(broken, { recursive: true, force: true });
    }
  });
}
