// The tour end to end: an address opens its step (object, seed and captions set), and every step played
// gives what its caption says (web/src/tour/steps.js `expect`; when the physics changes, this test says which step
// to rewrite; a what-if step's batch too). The steps run in turn on one page, as a teacher walks through them: each step sets up its own
// session, so no step depends on the one before.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT } from './server.mjs';
import { ART, RUN_TIMEOUT_MS, fixture, withPage, shot } from './helpers.mjs';

const ctx = fixture();
const { STEPS } = await import(pathToFileURL(join(ROOT, 'web', 'src', 'tour', 'steps.js')).href);

test('the tour covers the paper\'s examples, and an address opens its step', () => withPage(ctx, async ({ page }) => {
  for (const id of ['ruler', 'triangle-block', 'round-salt-shaker', 'clear-pitcher', 'garlic-press']) {
    assert.ok(STEPS.some((s) => s.object === id), `a step on the ${id}`);
  }
  assert.ok(STEPS.some((s) => s.expect.decision === 'accepted' && s.expect.training[0] === 3 && s.expect.training[1] === 3), 'a step whose prior is right at once');
  await page.waitForSelector('#tour-bar:not([hidden])');
  const step = STEPS.find((s) => s.id === 'triangle-block');
  assert.equal(await page.getAttribute('#tour-bar', 'data-step'), step.id);
  assert.equal(await page.textContent('#tour-title'), step.title);
  await page.waitForFunction((o) => window.__demo.state.object?.id === o && window.__demo.state.session?.config.object === o, step.object, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.__demo.state.session.config.seed), step.seed);
  await page.click('#tab-tour');
  assert.equal(await page.locator('#tour-list li').count(), STEPS.length);
}, { hash: '#tour/triangle-block' }));

test('every step of the tour, played, gives what it says', { timeout: RUN_TIMEOUT_MS * STEPS.length }, () => withPage(ctx, async ({ page }) => {
  await page.selectOption('#speed', '0');
  ctx.figures.tour = {};
  for (const step of STEPS) {
    await page.evaluate((id) => { location.hash = `tour/${id}`; }, step.id);
    await page.waitForFunction((s) => document.getElementById('tour-bar').dataset.step === s.id &&
      window.__demo.state.session?.config.object === s.object && /^Ready/.test(document.getElementById('tour-status').textContent), step, { timeout: 60000 });
    const played = await page.evaluate(() => window.__demo.tourPlayed ?? 0);
    const t0 = Date.now();
    await page.click('#btn-tour-play');
    await page.waitForFunction((n) => (window.__demo.tourPlayed ?? 0) > n, played, { timeout: RUN_TIMEOUT_MS });
    const status = await page.textContent('#tour-status');
    const s = await page.evaluate(() => { const x = window.__demo.state.session; return { decision: x.decision, picks: x.log.length, successes: x.log.filter((r) => r.trial.success).length }; });
    ctx.figures.tour[step.id] = { ...s, ms: Date.now() - t0 };
    assert.match(status, /as the step says/, `${step.id}: ${status}`);
    if (step.whatIf) {
      // A what-if step: its settings are the panel's, its caption says they are not the paper's, and its
      // batch (the paper's settings beside the step's, at the step's cell) is what `expect` says.
      const w = await page.evaluate(() => ({ values: window.__demo.state.whatIf.values, batch: window.__demo.whatIf.batch, config: window.__demo.state.session.config }));
      assert.deepEqual(w.values, step.whatIf.values);
      assert.match(await page.textContent('#tour-here'), /Not the paper's setting/);
      assert.equal(w.batch.arm, ctx.core.graspToArm(...step.whatIf.cell));
      assert.deepEqual([[w.batch.paper.successes, w.batch.paper.picks], [w.batch.changed.successes, w.batch.changed.picks]], [step.expect.batch.paper, step.expect.batch.changed]);
      assert.equal(await page.evaluate(() => location.hash), `#tour/${step.id}`, 'a tour step does not write a what-if address');
    }
    if (step.id === 'ruler') await shot(page, 'tour-step.png');
  }
}));
