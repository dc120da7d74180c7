// The Table 1 view end to end: three objects run on the worker pool give the rows the core's evaluateObject
// gives for the same seed (and, with GRASP_BANDIT_CLI set to a built binary, the whole document
// `grasp-bandit table1 --seed N --objects ... --json` prints: rows, totals, block rates, agreement counts); the
// table shows them beside the paper's rows; the JSON download is that document; Stop keeps the finished rows;
// axe-core finds nothing serious on the view and the keyboard reaches its buttons.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { RUN_TIMEOUT_MS, fixture, withPage, shot, axe } from './helpers.mjs';

const ctx = fixture();
const SEED = 1;
/** Three quick objects of different blocks at seed 1 (first grasp kept; learned after a few picks). */
const OBJECTS = ['shoe', 'round-salt-shaker', 'ruler'];

/** The native CLI's JSON document for `args` without its `produced_by`, or null when no binary is set. */
function cli(args) {
  const path = process.env.GRASP_BANDIT_CLI;
  if (!path || !existsSync(path)) return null;
  const run = spawnSync(path, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  assert.equal(run.status, 0, run.stderr);
  return JSON.parse(run.stdout);
}

/** Opens the Table 1 view with only `ids` checked and the seed set. */
async function setUp(page, ids, seed) {
  await page.click('#tab-table1');
  await page.click('#t1-objects-box summary');
  await page.click('#btn-t1-none');
  for (const id of ids) await page.check(`#t1-objects input[value="${id}"]`);
  await page.fill('#t1-seed', String(seed));
  await page.dispatchEvent('#t1-seed', 'change');
}

test('three objects\' rows equal the core\'s for the seed, beside the paper\'s; the JSON download is the CLI\'s document', () => withPage(ctx, async ({ page }) => {
  await setUp(page, OBJECTS, SEED);
  assert.equal(await page.textContent('#t1-objects-count'), `3 of ${ctx.core.objectIds().length}`);
  // The view runs the chosen objects in the catalog's order, the paper's.
  const ordered = ctx.core.objectIds().filter((id) => OBJECTS.includes(id));
  const command = await page.textContent('#t1-command');
  assert.equal(command, `grasp-bandit table1 --seed ${SEED} --algorithm pcb --objects ${ordered.join(',')} --json`);
  const t0 = Date.now();
  await page.click('#btn-t1-run');
  await page.waitForSelector('#view-table1[data-table1-done="3"]', { timeout: RUN_TIMEOUT_MS });
  ctx.figures.table1_three_objects_ms = Date.now() - t0;
  const report = await page.evaluate(() => window.__demo.state.table1.report);
  // Each row is the core's for the same config (evaluateObject under Node: the protocol `table1` runs).
  for (const id of OBJECTS) {
    const row = report.objects.find((r) => r.id === id);
    assert.deepEqual(row, ctx.core.evaluateObject({ object: id, seed: SEED }), id);
  }
  // The whole body is the core's table of those rows, as the CLI prints it.
  const rows = OBJECTS.map((id) => report.objects.find((r) => r.id === id));
  assert.deepEqual(report, ctx.core.table1Report(rows, { seed: SEED }));
  const native = cli(command.split(' ').slice(1));
  if (native) {
    const { produced_by: by, ...body } = native;
    assert.deepEqual(JSON.parse(JSON.stringify(report)), body, 'the CLI\'s document body');
    assert.deepEqual(by.arguments, command.split(' ').slice(1));
  }
  // The table: each object's row holds the paper's counts and the simulated ones.
  const paper = ctx.core.paperTable1();
  for (const id of OBJECTS) {
    const cells = await page.$$eval(`#t1-table tr[data-id="${id}"] td`, (tds) => tds.map((td) => td.textContent));
    const p = paper.find((x) => x.id === id), r = rows.find((x) => x.id === id);
    const frac = (c) => `${c[0]}/${c[1]}`;
    assert.deepEqual(cells.slice(1, 7), [frac(p.prior), frac(p.training), frac(p.marginal), frac(r.prior), frac(r.training), frac(r.marginal)], id);
  }
  assert.equal(await page.locator('#t1-table tr[data-done="1"]').count(), 3);
  assert.equal(await page.locator('#t1-blocks tbody tr').count(), 5, 'three blocks, the total and the paper\'s');
  assert.match(await page.textContent('#t1-agreement'), /In the paper's block: \d of 3/);
  // The totals' pooled Prior count with the core's 95 % interval.
  const prior = ctx.core.rateInterval(...report.totals.prior);
  const totals = await page.$$eval('#t1-blocks tbody tr', (trs) => trs.map((tr) => tr.textContent));
  assert.ok(totals[3].includes(`(${report.totals.prior.join('/')}; 95 % ${prior.low.toFixed(2)} to ${prior.high.toFixed(2)})`), totals[3]);
  // The JSON download: the core's report under the CLI's produced_by.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-t1-json')]);
  const doc = JSON.parse(readFileSync(await download.path(), 'utf8'));
  assert.equal(download.suggestedFilename(), `table1-pcb-seed${SEED}.json`);
  assert.deepEqual(doc.produced_by.arguments, command.split(' ').slice(1));
  assert.deepEqual(doc.produced_by.settings.objects, ordered);
  const { produced_by: _, ...docBody } = doc;
  assert.deepEqual(docBody, JSON.parse(JSON.stringify(report)));
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#btn-t1-csv')]);
  const lines = readFileSync(await csv.path(), 'utf8').trim().split('\n');
  assert.equal(lines.length, 4);
  assert.deepEqual(lines.slice(1).map((l) => l.split(',')[0]), report.objects.map((r) => r.id), 'CSV rows in the core\'s block order');
  await shot(page, 'table1-three.png');
}));

test('Stop keeps the finished rows and runs no more; the view is axe-clean and keyboard reachable', () => withPage(ctx, async ({ page }) => {
  await page.click('#tab-table1');
  await page.click('#btn-t1-run');
  await page.waitForFunction(() => Object.keys(window.__demo.state.table1?.rows ?? {}).length >= 1, null, { timeout: RUN_TIMEOUT_MS });
  // Stop in the same task as the count of rows finished by then.
  const before = await page.evaluate(() => {
    document.getElementById('btn-t1-stop').click();
    return Object.keys(window.__demo.state.table1.rows).length;
  });
  await page.waitForFunction(() => window.__demo.table1 && !window.__demo.state.table1.running, null, { timeout: RUN_TIMEOUT_MS });
  const { done, total, stopped, workers } = await page.evaluate(() => window.__demo.table1);
  assert.equal(total, ctx.core.objectIds().length);
  assert.ok(stopped && done >= 1 && done < total, `stopped after ${done} of ${total}`);
  // At most one object per worker was under way when Stop was pressed.
  assert.ok(done <= before + workers, `${done} rows after a stop at ${before}, on ${workers} workers`);
  assert.equal(await page.locator('#t1-table tr[data-done="1"]').count(), done);
  assert.match(await page.textContent('#t1-status'), /\(stopped\)/);
  assert.deepEqual(await axe(page), []);
  // Keyboard: from the view's tab, Tab reaches Run (the fields and the closed objects box first).
  await page.focus('#tab-table1');
  let n = 0;
  for (; n < 12 && !(await page.evaluate(() => document.activeElement?.id === 'btn-t1-run')); n++) await page.keyboard.press('Tab');
  assert.ok(n < 12, 'Run Table 1 is reached with Tab');
  ctx.figures.table1_tabs_to_run = n;
  await shot(page, 'table1-stopped.png');
}));
