// The oracle maps' views end to end: the truth panel, a page served with a single map, the race and the
// comparison, each on a page of its own; every number the page shows is checked against the npm package.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startServer } from './server.mjs';
import { oracleIndex } from '../../web/oracle-index.mjs';
import { ART, ORACLE_DIR, RUN_TIMEOUT_MS, fixture, withPage, shot, chooseObject, openRuler, runToDecision, oracleFiles } from './helpers.mjs';

const ctx = fixture();
/** The object the page opens on (the core's default session object); the truth and race tests use its map. */
const FIRST_OBJECT = 'ruler';

/** What the page says of the maps it has (web/src/truth/text.js mapsNote), as a pattern: `n` maps of `total` objects. */
const mapsNotePattern = (n, total) =>
  n === total ? new RegExp(`Every one of the ${total} objects has an oracle map`) : new RegExp(`Oracle maps exist for ${n} of the ${total} objects`);

test('the truth map shows the object\'s oracle map with the prior\'s and the learned grasp', () => withPage(ctx, async ({ page }) => {
  assert.ok(oracleFiles[FIRST_OBJECT], `data/oracle/ holds a map of the ${FIRST_OBJECT}`);
  await openRuler(page);
  await runToDecision(page);
  const decided = await page.evaluate(() => window.__demo.state.session.decision);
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
  ctx.figures.truth = { prior_arm: prior, prior_rate: map.rates[String(prior)], learned_arm: decided.arm, learned_rate: map.rates[String(decided.arm)] };
  const [x, y] = await page.evaluate((arm) => window.__demo.truthCellOrigin(arm), decided.arm);
  await page.locator('#cv-truth').hover({ position: { x: x + 2, y: y + 2 } });
  assert.match(await page.textContent('#truth-hover'), new RegExp(`^arm ${decided.arm}: .*true rate ${map.rates[String(decided.arm)].toFixed(2)}`));
  await page.locator('#truth-panel').screenshot({ path: join(ART, 'learn-truth.png') });
}));

test('with one map served, an object without one says so, the race and the comparison wait for two, and the map\'s object reveals it', async () => {
  // A folder of one map, of an object other than the one the page opens on (none if data/oracle/ has no other).
  const dir = mkdtempSync(join(tmpdir(), 'grasp-bandit-oracle-'));
  const one = oracleIndex(ORACLE_DIR).maps.find((m) => m.object !== FIRST_OBJECT);
  if (one) copyFileSync(join(ORACLE_DIR, one.file), join(dir, one.file));
  const alone = await startServer({ oracleDir: dir });
  try {
    await withPage(ctx, async ({ page }) => {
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
        await chooseObject(page, one.object);
        assert.ok(!(await page.isDisabled('#btn-reveal')));
        await page.click('#btn-reveal');
        await page.waitForSelector('#truth-panel[data-state="shown"]', { timeout: 30000 });
        assert.match(await page.textContent('#truth-info'), /favourite grasp arm \d+ .*true success rate \d+ %.*has not decided yet/s);
      }
    }, { url: alone.page });
  } finally {
    await alone.stop();
    rmSync(dir, { recursive: true, force: true });
  }
});

/**
 * The core's run of `algorithm` on `object` with the race's config, pull by pull (the npm package's
 * OracleBench over the same maps): [{pull, arm, success}] and its protocol result.
 */
function coreRace(config, object, algorithm, run) {
  const bench = new ctx.core.OracleBench({ maps: Object.values(oracleFiles), config });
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

test('a race of two algorithms on the oracle bandit counts every pick and ends as the core\'s runs do', () => withPage(ctx, async ({ page }) => {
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
  ctx.figures.race_open_ms = Date.now() - t0;
  await page.click('#btn-race-step');
  await page.waitForFunction(() => window.__demo.state.race.lanes.every((l) => l.log.length === 1) && !document.getElementById('btn-race-step').disabled, null, { timeout: 30000 });
  await page.waitForFunction(() => [0, 1].every((i) => /^1 picks, [01] successes/.test(document.getElementById(`lane${i}-info`).textContent)), null, { timeout: 5000 });
  await page.click('#btn-race-run');
  await page.waitForSelector('#race-verdict[data-done="1"]', { timeout: 60000 });
  const race = await page.evaluate(() => {
    const r = window.__demo.state.race;
    return { config: r.config, lanes: r.lanes.map((l) => ({ algorithm: l.algorithm, log: l.log, curve: l.curve, result: l.result })) };
  });
  for (const lane of race.lanes) {
    const expected = coreRace(race.config, FIRST_OBJECT, lane.algorithm, 3);
    assert.deepEqual(lane.log, expected.log, `${lane.algorithm}: the pulls`);
    assert.deepEqual(lane.result, expected.result, `${lane.algorithm}: the protocol's result`);
    assert.equal(lane.curve.length, lane.log.length + 1, 'one point per pick');
  }
  // The winner by the core's rule, which the page asked the core for too.
  const winner = ctx.core.raceWinner(race.lanes.map((l) => l.result));
  const verdict = await page.textContent('#race-verdict');
  const labels = Object.fromEntries(ctx.core.algorithms().map((a) => [a.id, a.label]));
  if (winner === undefined) assert.match(verdict, /A draw/);
  else {
    assert.match(verdict, new RegExp(`^${labels[race.lanes[winner].algorithm]} wins`));
    assert.equal(Number(await page.getAttribute('#cv-race-truth', 'data-winner-arm')), race.lanes[winner].result.decision.arm, 'the winner\'s grasp on the truth map');
  }
  ctx.figures.race = race.lanes.map((l) => ({ algorithm: l.algorithm, picks: l.result.training[1], arm: l.result.decision.arm, true_rate: l.result.learned_rate }));
  ctx.figures.race_ms = Date.now() - t0;
  await shot(page, 'race.png');
}));

test('the comparison over every object with a map is the core\'s oracleBandit report, drawn as a chart', () => withPage(ctx, async ({ page }) => {
  await page.click('#tab-oracle');
  await page.fill('#cmp-runs', '10');
  const t0 = Date.now();
  await page.click('#btn-compare');
  await page.waitForFunction(() => window.__demo.compared >= 1, null, { timeout: RUN_TIMEOUT_MS });
  ctx.figures.compare_10_runs_ms = Date.now() - t0;
  assert.match(await page.textContent('#cmp-status'), /^10 runs per object in/);
  const report = await page.evaluate(() => window.__demo.state.compare.report);
  const expected = ctx.core.oracleBandit({ maps: Object.values(oracleFiles), config: { ...ctx.core.defaultOracleBanditConfig(), runs: 10 } });
  assert.deepEqual(report, expected, 'the page\'s report is the core\'s');
  const n = report.algorithms.length;
  assert.equal(Number(await page.getAttribute('#cv-compare', 'data-points')), n + 4, 'one point per algorithm and two reference lines');
  assert.equal(await page.locator('#cmp-table tbody tr').count(), n);
  await shot(page, 'compare.png');
}));
