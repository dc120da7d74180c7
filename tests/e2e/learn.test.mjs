// The learning view end to end in headless Chromium (Debian's /usr/bin/chromium, never a download): each
// test on a page of its own. Run: node --test tests/e2e/ (needs pkg/ and `npm ci` in web/).
// The time to interactive is measured by scripts/bench-demo.mjs, not here.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { animationFps } from './server.mjs';
import {
  ART, RULER_SEED, RUN_TIMEOUT_MS, fixture, withPage, shot, canvasData, logRows, chooseObject, setSeed, openRuler,
  runToDecision, checkMatchesCore,
} from './helpers.mjs';

const ctx = fixture();

test('the page loads with the 30 objects and no console errors, and fills its controls from the core', () => withPage(ctx, async ({ page }) => {
  assert.equal(await page.locator('#object-grid [role="radio"]').count(), 30, 'the picker shows the 30 objects');
  const d = ctx.core.configDefaults();
  for (const [id, key] of [['p-k', 'k'], ['p-accept', 'accept'], ['p-reject', 'reject'], ['p-epsilon', 'epsilon'], ['p-max', 'max_tries']]) {
    assert.equal(Number(await page.inputValue(`#${id}`)), d.session.params[key], `${id} is the core's default`);
  }
  assert.equal(Number(await page.inputValue('#seed')), d.session.seed);
  const algorithms = await page.$$eval('#algorithm option', (os) => os.map((o) => [o.value, o.textContent]));
  assert.deepEqual(algorithms, ctx.core.algorithms().map((a) => [a.id, a.label]), 'the core\'s algorithm list');
  assert.equal(await page.textContent('#algorithm-about'), ctx.core.algorithms()[0].summary);
  assert.deepEqual(await page.$$eval('#st-family option', (os) => os.map((o) => o.value)), ctx.core.studyFamilies().map((f) => f.id));
  ctx.figures.timings_ms = await page.evaluate(() => window.__demo.timings);
  // The fields have no range of their own: a value the core refuses comes back in the core's words.
  await page.click('#params-box summary');
  await page.fill('#p-k', '1.5');
  await page.dispatchEvent('#p-k', 'change');
  await page.waitForFunction(() => /Could not start a session: config\.params\.k must be in \(0, 1\), got 1\.5/.test(document.getElementById('status').textContent));
}));

test('two different objects give different scans and 3D views', () => withPage(ctx, async ({ page }) => {
  await chooseObject(page, 'brush');
  const model1 = await canvasData(page, 'cv-model');
  const prior1 = await canvasData(page, 'cv-prior');
  await shot(page, 'learn-object-1.png');
  await chooseObject(page, 'mug');
  assert.notEqual(await canvasData(page, 'cv-model'), model1, 'the brush and the mug have the same model map');
  assert.notEqual(await canvasData(page, 'cv-prior'), prior1);
  assert.match(await page.textContent('#object-info'), /^Mug/);
  await shot(page, 'learn-object-2.png');
}));

/** What the page draws of the current object: 3D meshes and scan dots against the catalog's counts. */
function drawnObject(page) {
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

test('the 3D view draws the object\'s parts and the scan view its readings', () => withPage(ctx, async ({ page }) => {
  for (const id of ['ruler', 'mug', 'clear-pitcher', 'helicopter']) {
    await chooseObject(page, id);
    const v = await drawnObject(page);
    ctx.figures[`views_${id}`] = v;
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
  }
}));

test('five single picks change the arm-state map and the log; the animation frame rate is measured', () => withPage(ctx, async ({ page }) => {
  await page.selectOption('#speed', '1');
  // A seed at which the ruler does not decide within five picks (its prior's favourite fails).
  await setSeed(page, RULER_SEED);
  let map = await canvasData(page, 'cv-arms');
  for (let i = 1; i <= 5; i++) {
    await page.click('#btn-pick');
    await page.waitForFunction((n) => window.__demo.picks >= n && !document.getElementById('btn-pick').disabled, i, { timeout: 60000 });
    assert.equal(await logRows(page), i);
    if (i === 1) {
      // Frames per second while the first pick animates: a requestAnimationFrame counter in the page that
      // runs until the animation is over, and the 3D view's own count of the frames it drew.
      const m = await animationFps(page);
      ctx.figures.animation_fps = Math.round(m.fps * 10) / 10;
      ctx.figures.animation_scene_fps = Math.round(m.scene * 10) / 10;
      ctx.figures.software_gl = await page.evaluate(() => window.__demo.softwareGl);
      await page.locator('.view3d-panel').screenshot({ path: join(ART, 'learn-pick-end.png') });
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
}));

test('run to a decision, stopped and resumed, then the Prior vs Marginal check equals the core\'s Table 1 row', () => withPage(ctx, async ({ page }) => {
  await openRuler(page);
  const picksBefore = await page.evaluate(() => window.__demo.picks);
  const t0 = Date.now();
  await page.click('#btn-run');
  // Stop after a few picks: the worker steps the core session one pick at a time, so Stop lands between
  // two picks; running on afterwards continues the same session (the row below still matches the core).
  // The page clicks Stop itself as soon as the third pick is in: a Playwright click after a wait can come many
  // picks later on a loaded machine (its actionability checks and round trips), and the run may have decided by
  // then (CI saw that once: the wait for Stop below then timed out on a decided session).
  await page.evaluate((n) => new Promise((resolve) => {
    const poll = setInterval(() => {
      if (window.__demo.picks < n + 3) return;
      clearInterval(poll);
      document.getElementById('btn-run').click();
      resolve();
    }, 2);
  }), picksBefore);
  const tStop = Date.now();
  await page.waitForFunction(() => document.getElementById('btn-run').textContent === 'Run to decision', null, { timeout: 30000 });
  ctx.figures.stop_latency_ms = Date.now() - tStop;
  assert.ok(await page.isHidden('#result-panel'), `stopped before the decision (stopped at pick ${await page.evaluate(() => window.__demo.picks)})`);
  assert.ok(!(await page.isDisabled('#btn-pick')), 'One pick is enabled again after Stop');
  const stoppedAt = await page.evaluate(() => window.__demo.picks);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.__demo.picks), stoppedAt, 'no pick after Stop');
  await runToDecision(page);
  ctx.figures.run_to_decision_ms = Date.now() - t0;
  assert.match(await page.textContent('#result-card'), /Arm \d+/);
  const picks = (await page.evaluate(() => window.__demo.picks)) - picksBefore;
  ctx.figures.run_to_decision_picks = picks;
  assert.ok(picks >= 1 && picks <= 50, `picks: ${picks}`);
  assert.equal(await logRows(page), picks);
  const row = await checkMatchesCore(ctx, page);
  ctx.figures.check_ms = row.ms;
  ctx.figures.table1_row = { decision: row.decision, training: row.training, prior: row.prior, marginal: row.marginal };
  await shot(page, 'learn-decision.png');
}));

test('the check spread over a pool of workers gives the core\'s sequential Table 1 row', () => withPage(ctx, async ({ page }) => {
  // A browser that reports 8 cores gets a pool of min(8 - 1, 4) = 4 workers, so the check's two arms run on two
  // workers at once (on a 2-core machine the page's own pool has one worker: the test above).
  assert.equal(await page.evaluate(() => window.__demo.workers), 4, 'pool size for 8 cores');
  await openRuler(page);
  await runToDecision(page);
  const row = await checkMatchesCore(ctx, page);
  assert.notEqual(row.prior.arm, row.marginal.arm, `the ruler with seed ${RULER_SEED} has two arms to check`);
  assert.equal(row.workers, 2, 'one worker per arm');
  ctx.figures.pooled_check_ms = row.ms;
}, { cores: 8 }));

test('a small simulation study draws Figure 4 points', () => withPage(ctx, async ({ page }) => {
  await page.click('#tab-study');
  await page.fill('#st-runs', '100');
  await page.click('#btn-study');
  await page.waitForFunction(() => /runs in/.test(document.getElementById('st-info').textContent), null, { timeout: RUN_TIMEOUT_MS });
  const points = Number(await page.getAttribute('#cv-study', 'data-points'));
  ctx.figures.study_points = points;
  assert.ok(points > 10, `Figure 4 has ${points} points`);
  assert.ok(await page.locator('#st-table tbody tr').count() > 10);
  await shot(page, 'study.png');
}));

test('a phone-sized viewport (390 x 844) works', () => withPage(ctx, async ({ page }) => {
  const overflow = () => page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(await overflow() <= 1, 'the learning view is wider than the phone');
  await shot(page, 'phone-learn.png');
  await page.click('#btn-pick');
  await page.waitForFunction(() => window.__demo.picks >= 1, null, { timeout: 60000 });
  assert.equal(await logRows(page), 1);
  for (const view of ['oracle', 'study', 'tour', 'table1']) {
    await page.click(`#tab-${view}`);
    await shot(page, `phone-${view}.png`);
    assert.ok(await overflow() <= 1, `the ${view} view is wider than the phone`);
  }
}, { viewport: { width: 390, height: 844 } }));
