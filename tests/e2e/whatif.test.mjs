// The "what if" panel end to end: its fields are the package's tables (trialSettingsTable(),
// objectOverrideTable()) with the paper's value marked and the meaning on hover and focus; a changed setting
// restarts the session on it (the page's picks are the core's for the changed config and differ from the
// paper's), writes the address (which, opened in a new page, gives the same session), and runs the batch at the
// arm under study whose counts and intervals are the core's; a refused value is named by its field; "Back to the
// paper's settings" undoes it all; axe-core finds nothing serious and the keyboard reaches the panel.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT } from './server.mjs';
import { RULER_SEED, fixture, withPage, shot, axe, openRuler, newSession } from './helpers.mjs';

const ctx = fixture();
const W = await import(pathToFileURL(join(ROOT, 'web', 'src', 'whatif', 'settings.js')).href);

/** The panel's rows as the core gives them: the object override's first, then the trial settings'. */
const coreRows = () => [...ctx.core.objectOverrideTable(), ...ctx.core.trialSettingsTable()];

/** Sets what-if field `name` to `value` (a `change` event, as a reader's edit) and waits for the batch. */
async function setField(page, name, value) {
  const batches = await page.evaluate(() => window.__demo.whatIf?.batch ?? null);
  await newSession(page, () => page.$eval(`[data-setting="${name}"] input, [data-setting="${name}"] select`, (el, v) => {
    el.value = String(v);
    el.dispatchEvent(new Event('change'));
  }, value));
  await page.waitForFunction((b) => {
    const w = window.__demo.whatIf;
    return w && w.batch !== b && !w.batch.running;
  }, batches, { timeout: 120000 });
}

/** The core's batch for `config` at `arm`: the check's Prior-round picks, with the rate's interval. */
function coreBatch(config, arm) {
  const picks = ctx.core.protocolInfo().what_if_picks;
  const s = new ctx.core.LearningSession(config);
  try {
    const [successes, n] = s.checkArm(arm, picks, false);
    return { arm, successes, picks: n, interval: ctx.core.rateInterval(successes, n) };
  } finally {
    s.free();
  }
}

test('the changed values become the core\'s partial config and the address, and back', () => {
  const trial = ctx.core.trialSettingsTable(), overrides = ctx.core.objectOverrideTable();
  const values = { 'pad_friction_range[1]': 1.2, grip_force_n: 4, mass_factor: 3 };
  const patch = W.configPatch(values, trial, overrides);
  const low = trial.find((r) => r.name === 'pad_friction_range[0]').default;
  assert.deepEqual(patch, { trial: { pad_friction_range: [low, 1.2], grip_force_n: 4 }, object_override: { mass_factor: 3 } });
  // The core takes it: a session opens on it, with the other settings at their defaults.
  const s = new ctx.core.LearningSession({ object: 'ruler', ...patch });
  s.free();
  const hash = W.whatIfAddress({ object: 'ruler', seed: 2, arm: 854 }, values);
  assert.deepEqual(W.whatIfAt(hash, [...overrides, ...trial]), { object: 'ruler', seed: 2, arm: 854, values, unknown: [] });
  assert.deepEqual(W.whatIfAt('#what-if?grip_force_n=9&nosuch=1', trial).values, {}, 'a value at the paper\'s is no change');
  assert.deepEqual(W.whatIfAt('#what-if?nosuch=1', trial).unknown, ['nosuch']);
  assert.equal(W.whatIfAt('#tour/ruler', trial), null);
});

test('the panel\'s fields are the package\'s tables, the paper\'s value marked, the meaning on focus', () => withPage(ctx, async ({ page }) => {
  const rows = coreRows();
  const fields = await page.$$eval('#whatif-fields .whatif-field', (els) => els.map((el) => ({
    name: el.dataset.setting,
    value: el.querySelector('input, select').value,
    paper: el.querySelector('.whatif-paper').textContent,
    title: el.title,
  })));
  assert.deepEqual(fields.map((f) => f.name), rows.map((r) => r.name), 'one field per row, in the core\'s order');
  for (const [f, r] of fields.map((f, i) => [f, rows[i]])) {
    // A number is shown as the shortest decimal of the core's f32 (0.003, not 0.003000000026077032).
    assert.equal(f.value, W.valueText(r.default), `${r.name}: starts at the paper's value`);
    if (typeof r.default === 'number') assert.equal(Math.fround(Number(f.value)), Math.fround(r.default), r.name);
    assert.equal(f.paper, `paper's: ${f.value}`, `${r.name}: the paper's value marked`);
    assert.ok(f.title.includes(r.meaning), `${r.name}: its meaning on hover`);
  }
  // A row of names is a choice of the core's values.
  const pad = rows.find((r) => r.name === 'pad');
  assert.deepEqual(await page.$$eval('[data-setting="pad"] option', (os) => os.map((o) => o.value)), pad.values.map(String));
  // Focus shows the meaning and whether the value is sourced or assumed.
  await page.click('#whatif-box summary');
  await page.focus('[data-setting="grip_force_n"] input');
  const force = rows.find((r) => r.name === 'grip_force_n');
  assert.ok((await page.textContent('#whatif-hint')).includes(force.meaning));
  assert.match(await page.textContent('#whatif-hint'), new RegExp(force.basis));
}));

test('a changed setting changes the picks and the address; the batch is the core\'s; back to the paper\'s', () => withPage(ctx, async ({ page }) => {
  await openRuler(page);
  const paperConfig = await page.evaluate(() => window.__demo.state.session.config);
  await setField(page, 'servo_noise_m', 0.01);
  const { config, batch } = await page.evaluate(() => window.__demo.whatIf);
  assert.deepEqual(config.trial, { servo_noise_m: 0.01 }, 'only the changed setting goes to the core');
  assert.equal(config.seed, RULER_SEED);
  // The address carries the what-if.
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /^#what-if\?/);
  assert.equal(new URLSearchParams(hash.slice('#what-if?'.length)).get('servo_noise_m'), '0.01');
  assert.equal(await page.textContent('#whatif-title'), "(1 changed: not the paper's settings)");
  // The batch: the prior's favourite (no pick yet), under both settings, as the core counts them.
  const arm = (() => { const s = new ctx.core.LearningSession(paperConfig); try { return s.priorBestArm(); } finally { s.free(); } })();
  assert.equal(batch.arm, arm);
  assert.deepEqual(batch.changed, coreBatch(config, arm));
  assert.deepEqual(batch.paper, coreBatch(paperConfig, arm));
  assert.equal(await page.locator('#whatif-batch .whatif-side').count(), 2);
  // A pick with the changed setting is the core's pick for that config, and not the paper's.
  await page.click('#btn-pick');
  await page.waitForFunction(() => window.__demo.state.session.log.length === 1, null, { timeout: 60000 });
  const trial = await page.evaluate(() => window.__demo.state.session.log[0].trial);
  const first = (c) => { const s = new ctx.core.LearningSession(c); try { return s.step(false).record; } finally { s.free(); } };
  const changed = first(config), paper = first(paperConfig);
  assert.deepEqual([trial.executed.x_m, trial.executed.y_m, trial.success], [changed.executed_x_m, changed.executed_y_m, changed.success]);
  assert.notDeepEqual([changed.executed_x_m, changed.executed_y_m], [paper.executed_x_m, paper.executed_y_m], 'the servo error differs');
  await shot(page, 'whatif-panel.png');
  assert.deepEqual(await axe(page), []);
  // Back to the paper's settings: no change left, no address, the paper's config.
  await newSession(page, () => page.click('#btn-whatif-reset'));
  assert.equal(await page.evaluate(() => location.hash), '');
  assert.deepEqual(await page.evaluate(() => window.__demo.state.session.config), paperConfig);
  assert.equal(await page.locator('#whatif-fields .changed').count(), 0);
}));

test('a what-if address opens its session; a refused value is named by its field', () => withPage(ctx, async ({ page }) => {
  await page.waitForFunction(() => window.__demo.whatIf && !window.__demo.whatIf.batch.running, null, { timeout: 120000 });
  const { config, batch } = await page.evaluate(() => window.__demo.whatIf);
  assert.equal(config.object, 'ruler');
  assert.equal(config.seed, RULER_SEED);
  assert.deepEqual(config.object_override, { mass_factor: 3 });
  assert.equal(batch.arm, 862, 'the address\'s arm');
  assert.deepEqual(batch.changed, coreBatch(config, 862));
  assert.equal(await page.inputValue('[data-setting="mass_factor"] input'), '3');
  // A mass factor the core refuses: no session, the field named in the panel's line.
  await page.$eval('[data-setting="mass_factor"] input', (el) => { el.value = '9'; el.dispatchEvent(new Event('change')); });
  await page.waitForFunction(() => /mass_factor/.test(document.getElementById('whatif-note').textContent), null, { timeout: 60000 });
  assert.match(await page.textContent('#whatif-note'), /config\.object_override\.mass_factor must be from 0\.25 to 4, got 9/);
}, { hash: `#what-if?object=ruler&seed=${RULER_SEED}&arm=862&mass_factor=3` }));

test('the keyboard reaches the panel: its fields and buttons', () => withPage(ctx, async ({ page }) => {
  await page.focus('#btn-reset');
  const seen = [];
  for (let n = 0; n < 6; n++) {
    await page.keyboard.press('Tab');
    seen.push(await page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName));
  }
  assert.ok(seen.includes('SUMMARY'), `the what-if box is reached: ${seen}`);
  // Tab from the reset button to the box, Enter opens it, the next Tab is its first field.
  await page.focus('#btn-reset');
  for (let n = 0; n < 6 && (await page.evaluate(() => document.activeElement?.tagName)) !== 'SUMMARY'; n++) await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.dataset.setting), coreRows()[0].name, 'Tab reaches the first field');
  // Past the fields, the batch's button.
  for (let n = 0; n < 40 && (await page.evaluate(() => document.activeElement?.id)) !== 'btn-whatif-compare'; n++) await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'btn-whatif-compare');
}));

test('Table 1 runs with the what-if, says so, and its command carries the trial settings', () => withPage(ctx, async ({ page }) => {
  await page.selectOption('#speed', '0');
  await setField(page, 'servo_noise_m', 0.01);
  await page.click('#tab-table1');
  await page.click('#t1-objects-box summary');
  await page.click('#btn-t1-none');
  await page.check('#t1-objects input[value="shoe"]');
  await page.click('#btn-t1-run');
  await page.waitForSelector('#view-table1[data-table1-done="1"]', { timeout: 240000 });
  const row = await page.evaluate(() => window.__demo.state.table1.report.objects[0]);
  const seed = ctx.core.configDefaults().session.seed;
  assert.deepEqual(row, ctx.core.evaluateObject({ object: 'shoe', seed, trial: { servo_noise_m: 0.01 } }));
  assert.match(await page.textContent('#t1-whatif'), /not the paper's: servo_noise_m 0\.01 m/);
  assert.match(await page.textContent('#t1-command'), / --trial '\{"servo_noise_m":0\.01\}' --json$/);
}));
