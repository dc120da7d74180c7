// End-to-end test of the demo page in headless Chromium (Debian's /usr/bin/chromium, never a download).
// Run: node --test tests/e2e/   (needs the wasm package in pkg/: wasm-pack build --target web, and
// `npm ci` in web/). Screenshots go to tests/e2e/artifacts/. Prints the time to interactive and the
// frame rate during a pick animation.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { copyFileSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { startServer, launchBrowser, openDemo, animationFps, ROOT } from './server.mjs';
import { oracleIndex, readMaps } from '../../web/oracle-index.mjs';

const ART = join(ROOT, 'tests', 'e2e', 'artifacts');
const PKG_DIR = process.env.E2E_PKG_DIR ? resolve(process.env.E2E_PKG_DIR) : join(ROOT, 'pkg');
mkdirSync(ART, { recursive: true });

// A whole learning run simulates up to 50 rapier picks in wasm; give it room on a 2-core machine.
const RUN_TIMEOUT_MS = Number(process.env.E2E_RUN_TIMEOUT_MS || 240000);

let server, browser, core;
const figures = {};

/** The oracle map files of data/oracle/ (whatever it holds, as web/serve.mjs lists them), parsed, by object id. */
const ORACLE_DIR = join(ROOT, 'data', 'oracle');
const oracleFiles = readMaps(ORACLE_DIR);
/** The object the page opens on (main.js); the truth and race tests use its map. */
const FIRST_OBJECT = 'ruler';

before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  // The core itself, in Node: what the page's numbers must equal.
  core = await import(pathToFileURL(join(PKG_DIR, 'node.mjs')).href);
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
  // The number of check picks is the core's (Table 1's), on the button and the card.
  const n = core.protocolInfo().check_picks;
  assert.match(await page.textContent('#btn-check'), new RegExp(`\\(${n} picks each\\)`));
  assert.match(await page.textContent('#check-card'), new RegExp(`Prior.*\\d+ / ${n}.*Marginal.*\\d+ / ${n}`, 's'));
  const row = await page.evaluate(() => window.__demo.lastRow);
  const expected = core.evaluateObject(row.config);
  assert.deepEqual(row.decision, expected.decision, 'decision');
  assert.deepEqual(row.training, expected.training, 'training [successes, picks]');
  assert.equal(row.prior.arm, expected.prior_arm, 'prior arm');
  assert.deepEqual([row.prior.successes, row.prior.picks], expected.prior, 'Prior column');
  assert.deepEqual([row.marginal.successes, row.marginal.picks], expected.marginal, 'Marginal column');
  return { ...row, ms, core: expected };
}

/**
 * The ruler's seed for the tests that run to a decision: with it the ruler learns for 21 picks (its prior's
 * favourite fails) and ends on another arm, so a Stop after a few picks lands before the decision and the
 * check has two arms (`grasp-bandit table1 --seed 2 --objects ruler`).
 */
const RULER_SEED = 2;

/** A new session on the ruler with RULER_SEED, unanimated. */
async function openRuler(page) {
  await page.selectOption('#speed', '0');
  let sessions = await page.evaluate(() => window.__demo.sessions);
  await page.$eval('#seed', (el, seed) => { el.value = String(seed); el.dispatchEvent(new Event('change')); }, RULER_SEED);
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
  await openRuler(page);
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

test('the truth map shows the object\'s oracle map with the prior\'s and the learned grasp', async () => {
  const { page, errors } = desktop;
  assert.ok(oracleFiles[FIRST_OBJECT], `data/oracle/ holds a map of the ${FIRST_OBJECT}, the object the page opens on`);
  // The ruler with RULER_SEED, decided in the test above.
  const decided = await page.evaluate(() => window.__demo.state.session.decision);
  assert.ok(decided, 'a decided session');
  assert.equal(await page.getAttribute('#truth-panel', 'data-state'), 'hidden', 'the truth waits to be revealed');
  await page.click('#btn-reveal');
  await page.waitForSelector('#truth-panel[data-state="shown"]', { timeout: 30000 });
  assert.equal(await page.textContent('#btn-reveal'), 'Hide the truth');
  const map = oracleFiles[FIRST_OBJECT];
  assert.equal(Number(await page.getAttribute('#cv-truth', 'data-covered')), Object.keys(map.rates).length, 'every measured arm drawn');
  assert.equal(Number(await page.getAttribute('#cv-truth', 'data-learned-arm')), decided.arm, 'the learned arm is marked');
  const prior = await page.evaluate(() => window.__demo.state.session.scan.bestArm);
  const info = await page.textContent('#truth-info');
  const pct = (arm) => `${Math.round(map.rates[String(arm)] * 100)} %`;
  assert.match(info, new RegExp(`favourite grasp arm ${prior} \\(.*?\\): true success rate ${pct(prior)}`), info);
  assert.match(info, new RegExp(`accepted arm ${decided.arm} \\(.*?\\): true success rate ${pct(decided.arm)}`), info);
  figures.truth = { prior_arm: prior, prior_rate: map.rates[String(prior)], learned_arm: decided.arm, learned_rate: map.rates[String(decided.arm)] };
  // Hovering the learned arm's cell gives the map's rate there.
  const [x, y] = await page.evaluate((arm) => window.__demo.truthCellOrigin(arm), decided.arm);
  await page.locator('#cv-truth').hover({ position: { x: x + 2, y: y + 2 } });
  assert.match(await page.textContent('#truth-hover'), new RegExp(`^arm ${decided.arm}: .*true rate ${map.rates[String(decided.arm)].toFixed(2)}`));
  await page.locator('#truth-panel').screenshot({ path: join(ART, 'learn-truth.png') });
  await shot(page, 'learn-truth-page.png');
  assert.deepEqual(errors, []);
});

test('with one map served, an object without one says so, the race and the comparison wait for two, and the map\'s object reveals it', async () => {
  // A folder of one map, of an object other than the one the page opens on (none if data/oracle/ has no other).
  const dir = mkdtempSync(join(tmpdir(), 'grasp-bandit-oracle-'));
  const one = oracleIndex(ORACLE_DIR).maps.find((m) => m.object !== FIRST_OBJECT);
  if (one) copyFileSync(join(ORACLE_DIR, one.file), join(dir, one.file));
  const alone = await startServer({ oracleDir: dir });
  const opened = await openDemo(browser, alone.page);
  try {
    const { page, errors } = opened;
    assert.equal(opened.loadError, undefined);
    const total = await page.evaluate(() => window.__demo.state.objects.length);
    assert.equal(await page.evaluate(() => window.__demo.state.object.id), FIRST_OBJECT);
    assert.equal(await page.getAttribute('#truth-panel', 'data-state'), 'none');
    assert.ok(await page.isDisabled('#btn-reveal'));
    const note = one ? mapsNotePattern(1, total) : /No oracle maps are served/;
    const name = (await page.evaluate(() => window.__demo.state.object.name)).toLowerCase();
    assert.match(await page.textContent('#truth-info'), new RegExp(`no oracle map of the ${name} yet.*${note.source}`, 's'));
    await page.click('#tab-oracle');
    assert.match(await page.textContent('#maps-note'), note);
    // Neighbour PCB's held-out kernel is fitted on the other objects' maps: one map is not enough.
    assert.ok(await page.isDisabled('#btn-race-start'));
    assert.ok(await page.isDisabled('#btn-compare'));
    assert.equal(await page.locator('#race-object option').count(), one ? 1 : 0);
    await page.click('#tab-learn');
    if (one) {
      const before = await page.evaluate(() => window.__demo.sessions);
      await page.click(`#object-grid button[data-id="${one.object}"]`);
      await page.waitForFunction((n) => window.__demo.sessions > n, before, { timeout: 60000 });
      assert.ok(!(await page.isDisabled('#btn-reveal')));
      await page.click('#btn-reveal');
      await page.waitForSelector('#truth-panel[data-state="shown"]', { timeout: 30000 });
      assert.match(await page.textContent('#truth-info'), /favourite grasp arm \d+ .*true success rate \d+ %.*has not decided yet/s);
    }
    assert.deepEqual(errors, []);
  } finally {
    await opened.context.close();
    await alone.stop();
    rmSync(dir, { recursive: true, force: true });
  }
});

/**
 * The core's run of `algorithm` on `object` with the race's config, pull by pull (the npm package's
 * OracleBench over the same maps): [{pull, arm, success}] and its protocol result.
 */
function coreRace(config, object, algorithm, run) {
  const bench = new core.OracleBench({ maps: Object.values(oracleFiles), config });
  const session = bench.session(object, algorithm, run);
  try {
    const log = [];
    for (let e; (e = session.step());) log.push({ pull: e.index + 1, arm: e.arm, success: e.success });
    return { log, result: session.finish() };
  } finally {
    session.free();
    bench.free();
  }
}

/** What the page says of the maps it has (views.js mapsNote), as a pattern: `n` maps of `total` objects. */
const mapsNotePattern = (n, total) =>
  n === total ? new RegExp(`Every one of the ${total} objects has an oracle map`) : new RegExp(`Oracle maps exist for ${n} of the ${total} objects`);

test('a race of two algorithms on the oracle bandit counts every pick and ends as the core\'s runs do', async () => {
  const { page, errors } = desktop;
  await page.click('#tab-oracle');
  const total = await page.evaluate(() => window.__demo.state.objects.length);
  assert.match(await page.textContent('#maps-note'), mapsNotePattern(Object.keys(oracleFiles).length, total));
  assert.equal(await page.locator('#race-object option').count(), Object.keys(oracleFiles).length, 'every map\'s object can race');
  await page.selectOption('#race-object', FIRST_OBJECT);
  await page.selectOption('#race-a', 'pcb');
  await page.selectOption('#race-b', 'neighbour-pcb');
  await page.fill('#race-run', '3');
  await page.selectOption('#race-pace', '0');
  const t0 = Date.now();
  await page.click('#btn-race-start');
  await page.waitForFunction(() => window.__demo.races >= 1 && !document.getElementById('btn-race-step').disabled, null, { timeout: 60000 });
  figures.race_open_ms = Date.now() - t0;
  // Picks counted step by step: one pick each.
  await page.click('#btn-race-step');
  await page.waitForFunction(() => window.__demo.state.race.lanes.every((l) => l.log.length === 1) && !document.getElementById('btn-race-step').disabled, null, { timeout: 30000 });
  // The lanes are drawn at the next frame.
  await page.waitForFunction(() => [0, 1].every((i) => /^1 picks, [01] successes/.test(document.getElementById(`lane${i}-info`).textContent)), null, { timeout: 5000 });
  await page.click('#btn-race-run');
  await page.waitForSelector('#race-verdict[data-done="1"]', { timeout: 60000 });
  const race = await page.evaluate(() => {
    const r = window.__demo.state.race;
    return { config: r.config, object: r.object, run: r.run, lanes: r.lanes.map((l) => ({ algorithm: l.algorithm, log: l.log, curve: l.curve, result: l.result })) };
  });
  // Every pull, the decision and the protocol's counts are the core's for the same seed and run.
  for (const lane of race.lanes) {
    const expected = coreRace(race.config, FIRST_OBJECT, lane.algorithm, 3);
    assert.deepEqual(lane.log, expected.log, `${lane.algorithm}: the pulls`);
    assert.deepEqual(lane.result, expected.result, `${lane.algorithm}: the protocol's result`);
    assert.equal(lane.curve.length, lane.log.length + 1, 'one point per pick');
  }
  const [a, b] = race.lanes.map((l) => l.result);
  const winner = a.learned_rate !== b.learned_rate ? (a.learned_rate > b.learned_rate ? 0 : 1)
    : a.training[1] !== b.training[1] ? (a.training[1] < b.training[1] ? 0 : 1) : null;
  const verdict = await page.textContent('#race-verdict');
  const names = { pcb: 'PCB', 'neighbour-pcb': 'Neighbour PCB' };
  if (winner === null) assert.match(verdict, /A draw/);
  else {
    assert.match(verdict, new RegExp(`^${names[race.lanes[winner].algorithm]} wins`));
    assert.equal(Number(await page.getAttribute('#cv-race-truth', 'data-winner-arm')), race.lanes[winner].result.decision.arm, 'the winner\'s grasp on the truth map');
  }
  figures.race = race.lanes.map((l) => ({ algorithm: l.algorithm, picks: l.result.training[1], arm: l.result.decision.arm, true_rate: l.result.learned_rate }));
  figures.race_ms = Date.now() - t0;
  await shot(page, 'race.png');
  assert.deepEqual(errors, []);
});

test('the comparison over every object with a map is the core\'s oracleBandit report, drawn as a chart', async () => {
  const { page, errors } = desktop;
  await page.fill('#cmp-runs', '10');
  const t0 = Date.now();
  await page.click('#btn-compare');
  await page.waitForFunction(() => window.__demo.compared >= 1, null, { timeout: RUN_TIMEOUT_MS });
  figures.compare_10_runs_ms = Date.now() - t0;
  assert.match(await page.textContent('#cmp-status'), /^10 runs per object in/);
  const report = await page.evaluate(() => window.__demo.state.compare.report);
  const expected = core.oracleBandit({ maps: Object.values(oracleFiles), config: { ...core.defaultOracleBanditConfig(), runs: 10 } });
  assert.deepEqual(report, expected, 'the page\'s report is the core\'s');
  assert.equal(report.objects.length, Object.keys(oracleFiles).length, 'every object with a map');
  const n = report.algorithms.length;
  assert.equal(Number(await page.getAttribute('#cv-compare', 'data-points')), n + 4, 'one point per algorithm and two reference lines');
  assert.equal(await page.locator('#cmp-table tbody tr').count(), n);
  figures.compare = report.algorithms.map((x) => ({ algorithm: x.algorithm, learned: +x.learned_rate.mean.toFixed(3), picks: +x.training_picks.mean.toFixed(1) }));
  await shot(page, 'compare.png');
  await page.click('#tab-learn');
  assert.deepEqual(errors, []);
});

test('the check spread over a pool of workers gives the core\'s sequential Table 1 row', async () => {
  // A browser that reports 8 cores gets a pool of min(8 - 1, 4) = 4 workers, so the check's two arms run on two
  // workers at once (on a 2-core machine the page's own pool has one worker: the test above).
  const pooled = await openPage({ width: 1400, height: 1000 }, { cores: 8 });
  const { page, errors } = pooled;
  assert.equal(await page.evaluate(() => window.__demo.workers), 4, 'pool size for 8 cores');
  await openRuler(page);
  await page.click('#btn-run');
  await page.waitForSelector('#result-panel:not([hidden])', { timeout: RUN_TIMEOUT_MS });
  const row = await checkMatchesCore(page);
  assert.notEqual(row.prior.arm, row.marginal.arm, `the ruler with seed ${RULER_SEED} has two arms to check`);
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
  await page.click('#tab-oracle');
  await shot(page, 'phone-oracle.png');
  const overflowOracle = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflowOracle <= 1, `oracle view is ${overflowOracle} px wider than the phone`);
  await page.click('#tab-study');
  await shot(page, 'phone-study.png');
  const overflowStudy = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflowStudy <= 1, `study view is ${overflowStudy} px wider than the phone`);
  assert.deepEqual(errors, []);
  await phone.context.close();
});
