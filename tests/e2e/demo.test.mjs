// End-to-end test of the demo page in headless Chromium (Debian's /usr/bin/chromium, never a download).
// Run: node --test tests/e2e/   (needs the wasm package in pkg/: wasm-pack build --target web, and
// `npm ci` in web/). Screenshots go to tests/e2e/artifacts/. Prints the time to interactive and the
// frame rate during a pick animation.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { startServer, launchBrowser, openDemo, animationFps, ROOT } from './server.mjs';

const ART = join(ROOT, 'tests', 'e2e', 'artifacts');
const PKG_DIR = process.env.E2E_PKG_DIR ? resolve(process.env.E2E_PKG_DIR) : join(ROOT, 'pkg');
mkdirSync(ART, { recursive: true });

// A whole learning run simulates up to 50 rapier picks in wasm; give it room on a 2-core machine.
const RUN_TIMEOUT_MS = Number(process.env.E2E_RUN_TIMEOUT_MS || 240000);

let server, browser;
const figures = {};

before(async () => {
  server = await startServer();
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
  console.log(`# e2e figures: ${JSON.stringify(figures)}`);
});

/** The demo page, interactive, recording console errors and uncaught exceptions. */
async function openPage(viewport, options = {}) {
  const opened = await openDemo(browser, server.page, { viewport, ...options });
  assert.equal(opened.loadError, undefined, `the page could not load the wasm core: ${opened.loadError}`);
  return opened;
}

/** Full-page screenshot from the top (the sticky controls would otherwise follow the last scroll). */
async function shot(page, name) {
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: join(ART, name), fullPage: true });
}

const canvasData = (page, id) => page.evaluate((i) => document.getElementById(i).toDataURL(), id);
const logRows = (page) => page.locator('#log tbody tr').count();

async function chooseObject(page, index) {
  const before = await page.evaluate(() => window.__demo.sessions);
  const button = page.locator('#object-grid button').nth(index);
  const name = await button.textContent();
  await button.click();
  await page.waitForFunction((n) => window.__demo.sessions > n, before, { timeout: 60000 });
  return name;
}

/**
 * Clicks the Prior vs Marginal check of a decided session and checks that the page's Table 1 row is the one
 * `evaluateObject` (the core's sequential Table 1 protocol, as `grasp-bandit table1` runs it) gives for the
 * same object, algorithm, parameters and seed, however many workers the page spread the check over.
 * Returns the page's row with the check's wall time.
 */
async function checkMatchesCore(page) {
  const t0 = Date.now();
  await page.click('#btn-check');
  await page.waitForSelector('#check-card[data-done="1"]', { timeout: RUN_TIMEOUT_MS });
  const ms = Date.now() - t0;
  assert.match(await page.textContent('#check-card'), /Prior.*\d+ \/ 10.*Marginal.*\d+ \/ 10/s);
  const row = await page.evaluate(() => window.__demo.lastRow);
  const core = await import(pathToFileURL(join(PKG_DIR, 'node.mjs')).href);
  const expected = core.evaluateObject(row.config);
  assert.deepEqual(row.decision, expected.decision, 'decision');
  assert.deepEqual(row.training, expected.training, 'training [successes, picks]');
  assert.equal(row.prior.arm, expected.prior_arm, 'prior arm');
  assert.deepEqual([row.prior.successes, row.prior.picks], expected.prior, 'Prior column');
  assert.deepEqual([row.marginal.successes, row.marginal.picks], expected.marginal, 'Marginal column');
  return { ...row, ms, core: expected };
}

/** A new session on the ruler with seed 1 (it learns for a few dozen picks: its prior's favourite twists out), unanimated. */
async function openRulerSeed1(page) {
  await page.selectOption('#speed', '0');
  let sessions = await page.evaluate(() => window.__demo.sessions);
  await page.$eval('#seed', (el) => { el.value = '1'; el.dispatchEvent(new Event('change')); });
  await page.waitForFunction((n) => window.__demo.sessions > n, sessions, { timeout: 60000 });
  sessions = await page.evaluate(() => window.__demo.sessions);
  await page.click('#object-grid button[data-id="ruler"]');
  await page.waitForFunction((n) => window.__demo.sessions > n, sessions, { timeout: 60000 });
}

let desktop;

test('the page loads with no console errors and is interactive quickly', async () => {
  desktop = await openPage({ width: 1400, height: 1000 });
  const { page, errors, wall } = desktop;
  const tti = await page.evaluate(() => window.__demo.ttiFromNavigation_ms);
  figures.tti_ms = Math.round(tti);
  figures.tti_wall_ms = wall;
  // Milliseconds after navigation start at which: modules ran, wasm was ready, the catalog was drawn,
  // the first object's scan and bandit were ready.
  figures.tti_steps_ms = await page.evaluate(() => window.__demo.timings);
  console.log(`# time to interactive: ${tti.toFixed(0)} ms after navigation start (${wall} ms wall, incl. first object scan)`);
  assert.equal(await page.locator('#object-grid button').count(), 30, 'the picker shows the 30 objects');
  assert.deepEqual(errors, []);
});

test('two different objects give different scans and 3D views', async () => {
  const { page, errors } = desktop;
  const first = await chooseObject(page, 0);
  const model1 = await canvasData(page, 'cv-model');
  const prior1 = await canvasData(page, 'cv-prior');
  await shot(page, 'learn-object-1.png');
  const second = await chooseObject(page, 20);
  assert.notEqual(first, second);
  assert.notEqual(await canvasData(page, 'cv-model'), model1, `${first} and ${second} have the same model map`);
  assert.notEqual(await canvasData(page, 'cv-prior'), prior1);
  assert.match(await page.textContent('#object-info'), new RegExp(second.trim()));
  await shot(page, 'learn-object-2.png');
  assert.deepEqual(errors, []);
});

/** What the page draws of the current object: 3D meshes and scan dots against the catalog's counts. */
async function views(page) {
  return page.evaluate(() => {
    const info = document.getElementById('object-info').textContent;
    const v3 = document.getElementById('view3d').dataset;
    const scan = document.getElementById('cv-scan').dataset;
    return {
      catalogParts: Number((info.match(/(\d+) parts?\b/) || [])[1]),
      catalogTransparent: Number((info.match(/(\d+) invisible to IR/) || [0, 0])[1]),
      meshes: Number(v3.parts),
      transparentMeshes: Number(v3.transparentParts),
      readingCount: Number((document.getElementById('scan-count').textContent.match(/\d+/) || [])[0]),
      dots: Number(scan.readings),
      objectDots: Number(scan.objectReadings),
      unobserved: Number(document.getElementById('cv-parzen').dataset.unobserved),
    };
  });
}

test('the 3D view draws the object\'s parts and the scan view its readings', async () => {
  const { page, errors } = desktop;
  for (const id of ['ruler', 'mug', 'clear-pitcher', 'helicopter']) {
    const before = await page.evaluate(() => window.__demo.sessions);
    await page.click(`#object-grid button[data-id="${id}"]`);
    await page.waitForFunction((n) => window.__demo.sessions > n, before, { timeout: 60000 });
    const v = await views(page);
    figures[`views_${id}`] = v;
    assert.ok(v.catalogParts >= 1, `${id}: no part count in the object info`);
    assert.equal(v.meshes, v.catalogParts, `${id}: one mesh per catalog part`);
    assert.equal(v.transparentMeshes, v.catalogTransparent, `${id}: transparent parts drawn see-through`);
    assert.ok(v.readingCount > 100, `${id}: ${v.readingCount} readings`);
    assert.equal(v.dots, v.readingCount, `${id}: one dot per IR reading`);
    assert.ok(v.objectDots > 0 && v.objectDots < v.dots, `${id}: ${v.objectDots} of ${v.dots} readings on the object`);
    assert.ok(Number.isInteger(v.unobserved) && v.unobserved >= 0, `${id}: the depth map counts unobserved cells`);
    if (id === 'clear-pitcher') {
      assert.ok(v.transparentMeshes > 0, 'the clear pitcher has see-through parts');
      await page.locator('.view3d-panel').screenshot({ path: join(ART, 'learn-clear-pitcher-3d.png') });
      await page.locator('#cv-scan').screenshot({ path: join(ART, 'learn-clear-pitcher-scan.png') });
    }
    if (id === 'helicopter') await page.locator('.view3d-panel').screenshot({ path: join(ART, 'learn-helicopter-3d.png') });
  }
  assert.deepEqual(errors, []);
});

test('five single picks change the arm-state map and the log; the animation frame rate is measured', async () => {
  const { page, errors } = desktop;
  await page.selectOption('#speed', '1');
  let map = await canvasData(page, 'cv-arms');
  let rows = 0;
  for (let i = 1; i <= 5; i++) {
    if (await page.isVisible('#result-panel')) {
      // The bandit decided before five picks (e.g. three straight successes): start again with another seed.
      const sessions = await page.evaluate(() => window.__demo.sessions);
      await page.$eval('#seed', (el) => { el.value = String(Number(el.value) + 1); el.dispatchEvent(new Event('change')); });
      await page.waitForFunction((n) => window.__demo.sessions > n, sessions, { timeout: 60000 });
      rows = 0;
      map = await canvasData(page, 'cv-arms');
    }
    await page.click('#btn-pick');
    await page.waitForFunction((n) => window.__demo.picks >= n, i, { timeout: 60000 });
    await page.waitForFunction(() => !document.getElementById('btn-pick').disabled ||
      !document.getElementById('result-panel').hidden, null, { timeout: 60000 });
    rows += 1;
    assert.equal(await logRows(page), rows);
    if (i === 1) {
      // Frames per second while the first pick animates: a requestAnimationFrame counter in the page that
      // runs until the animation is over, and the 3D view's own count of the frames it drew.
      const m = await animationFps(page);
      figures.animation_fps = Math.round(m.fps * 10) / 10;
      figures.animation_scene_fps = Math.round(m.scene * 10) / 10;
      figures.animation_ms = Math.round(m.ms);
      figures.software_gl = await page.evaluate(() => window.__demo.softwareGl);
      console.log(`# frames per second during a pick animation: ${m.fps.toFixed(1)} (rAF counter over ${m.ms.toFixed(0)} ms; frames drawn by the 3D view: ${m.scene.toFixed(1)}/s)`);
      await page.locator('.view3d-panel').screenshot({ path: join(ART, 'learn-pick-end.png') });
    }
    if (i === 2) {
      await page.waitForTimeout(900);
      await page.locator('.view3d-panel').screenshot({ path: join(ART, 'learn-pick-animation.png') });
    }
    await page.waitForTimeout(50);
    const now = await canvasData(page, 'cv-arms');
    assert.notEqual(now, map, `pick ${i} did not change the arm-state map`);
    map = now;
  }
  // Hovering the latest arm's cell names that arm and the cell the core's armToGrasp gives it (the log's).
  const latest = await page.evaluate(() => {
    const s = window.__demo.state.session;
    const [x, y] = window.__demo.armCellOrigin(s.latest);
    return { arm: s.latest, grasp: s.log[s.log.length - 1].grasp, x, y };
  });
  await page.locator('#cv-arms').hover({ position: { x: latest.x + 2, y: latest.y + 2 } });
  assert.match(await page.textContent('#arm-hover'), new RegExp(`^arm ${latest.arm}: cell \\(${latest.grasp.ix}, ${latest.grasp.iy}\\)`));
  const counts = JSON.parse(await page.getAttribute('#cv-arms', 'data-counts'));
  assert.ok(counts.untried < 1764, `arms were tried: ${JSON.stringify(counts)}`);
  assert.ok(Number(await page.getAttribute('#cv-picks', 'data-points')) > 0);
  await shot(page, 'learn-after-5-picks.png');
  assert.deepEqual(errors, []);
});

test('run to a decision, then the Prior vs Marginal check', async () => {
  const { page, errors } = desktop;
  await openRulerSeed1(page);
  const picksBefore = await page.evaluate(() => window.__demo.picks);
  const t0 = Date.now();
  await page.click('#btn-run');
  // Stop after a few picks: the worker steps the core session one pick at a time, so Stop lands between
  // two picks; running on afterwards continues the same session (the row below still matches the core).
  await page.waitForFunction((n) => window.__demo.picks >= n + 3, picksBefore, { timeout: RUN_TIMEOUT_MS });
  const tStop = Date.now();
  await page.click('#btn-run');
  await page.waitForFunction(() => document.getElementById('btn-run').textContent === 'Run to decision' &&
    !document.getElementById('btn-pick').disabled, null, { timeout: 30000 });
  figures.stop_latency_ms = Date.now() - tStop;
  assert.ok(await page.isHidden('#result-panel'), 'stopped before the decision');
  const stoppedAt = await page.evaluate(() => window.__demo.picks);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.__demo.picks), stoppedAt, 'no pick after Stop');
  figures.stopped_after_picks = stoppedAt - picksBefore;
  await page.click('#btn-run');
  await page.waitForSelector('#result-panel:not([hidden])', { timeout: RUN_TIMEOUT_MS });
  figures.run_to_decision_ms = Date.now() - t0;
  const card = await page.textContent('#result-card');
  assert.match(card, /Arm \d+/);
  figures.decision = card.replace(/\s+/g, ' ').trim();
  const picks = (await page.evaluate(() => window.__demo.picks)) - picksBefore;
  figures.run_to_decision_picks = picks;
  assert.ok(picks >= 1 && picks <= 50, `picks: ${picks}`);
  assert.equal(await logRows(page), picks);
  const row = await checkMatchesCore(page);
  figures.check = await page.evaluate(() => document.getElementById('check-card').textContent.replace(/\s+/g, ' ').trim());
  figures.check_ms = row.ms;
  figures.check_workers = row.workers;
  figures.table1_row = row;
  await shot(page, 'learn-decision.png');
  assert.deepEqual(errors, []);
});

test('the check spread over a pool of workers gives the core\'s sequential Table 1 row', async () => {
  // A browser that reports 8 cores gets a pool of min(8 - 1, 4) = 4 workers, so the check's two arms run on two
  // workers at once (on a 2-core machine the page's own pool has one worker: the test above).
  const pooled = await openPage({ width: 1400, height: 1000 }, { cores: 8 });
  const { page, errors } = pooled;
  assert.equal(await page.evaluate(() => window.__demo.workers), 4, 'pool size for 8 cores');
  await openRulerSeed1(page);
  await page.click('#btn-run');
  await page.waitForSelector('#result-panel:not([hidden])', { timeout: RUN_TIMEOUT_MS });
  const row = await checkMatchesCore(page);
  assert.notEqual(row.prior.arm, row.marginal.arm, 'the ruler with seed 1 has two arms to check');
  assert.equal(row.workers, 2, 'one worker per arm');
  figures.pooled_check_ms = row.ms;
  figures.pooled_check_workers = row.workers;
  const counts = (r) => [r.prior, r.marginal];
  if (figures.table1_row) assert.deepEqual(counts(row), counts(figures.table1_row), 'the same counts as on one worker');
  assert.deepEqual(errors, []);
  await pooled.context.close();
});

test('a small simulation study draws Figure 4 points', async () => {
  const { page, errors } = desktop;
  await page.click('#tab-study');
  await page.fill('#st-runs', '100');
  await page.click('#btn-study');
  await page.waitForFunction(() => /runs in/.test(document.getElementById('st-info').textContent), null, { timeout: RUN_TIMEOUT_MS });
  const points = Number(await page.getAttribute('#cv-study', 'data-points'));
  figures.study_points = points;
  assert.ok(points > 10, `Figure 4 has ${points} points`);
  assert.ok(await page.locator('#st-table tbody tr').count() > 10);
  await shot(page, 'study.png');
  assert.deepEqual(errors, []);
  await desktop.context.close();
});

test('a phone-sized viewport (390 x 844) works', async () => {
  const phone = await openPage({ width: 390, height: 844 });
  const { page, errors } = phone;
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 1, `page is ${overflow} px wider than the phone`);
  await shot(page, 'phone-learn.png');
  await page.click('#btn-pick');
  await page.waitForFunction(() => window.__demo.picks >= 1, null, { timeout: 60000 });
  assert.equal(await logRows(page), 1);
  await page.click('#tab-study');
  await shot(page, 'phone-study.png');
  const overflowStudy = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflowStudy <= 1, `study view is ${overflowStudy} px wider than the phone`);
  assert.deepEqual(errors, []);
  await phone.context.close();
});
