// Access: axe-core (injected into the page) finds no serious or critical violation on any view; the Tab
// order reaches the learning controls in a few presses (a skip link, the object list as one radio group);
// the arrow keys move through the objects.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fixture, withPage, axe, chooseObject } from './helpers.mjs';

const ctx = fixture();

/** Puts the keyboard's starting point at the top of the page (as after loading it). */
const toTop = (page) => page.evaluate(() => {
  document.body.tabIndex = -1;
  document.body.focus();
  document.body.removeAttribute('tabindex');
  window.scrollTo(0, 0);
});

/** Presses Tab from the top of the page until `id` has the focus; returns the count (null after `max`). */
async function tabsTo(page, id, max = 80) {
  await toTop(page);
  for (let n = 1; n <= max; n++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((i) => document.activeElement?.id === i, id)) return n;
  }
  return null;
}

test('no serious or critical axe-core violation on any view', () => withPage(ctx, async ({ page }) => {
  // The learning view with a pick made, so its panels hold content.
  await page.selectOption('#speed', '0');
  await page.click('#btn-pick');
  await page.waitForFunction(() => window.__demo.picks >= 1 && !document.getElementById('btn-pick').disabled, null, { timeout: 60000 });
  const found = {};
  found.learn = await axe(page);
  for (const view of ['tour', 'oracle', 'study', 'table1']) {
    await page.click(`#tab-${view}`);
    found[view] = await axe(page);
  }
  await page.evaluate(() => { location.hash = 'tour/ruler'; });
  await page.waitForSelector('#tour-bar:not([hidden])');
  found.tourStep = await axe(page);
  for (const [view, violations] of Object.entries(found)) assert.deepEqual(violations, [], `${view}: ${JSON.stringify(violations, null, 1)}`);
}));

test('the Tab order reaches "One pick" in a few presses, and the skip link in one more', () => withPage(ctx, async ({ page }) => {
  const presses = await tabsTo(page, 'btn-pick');
  ctx.figures.tabs_to_one_pick = presses;
  assert.ok(presses !== null && presses <= 10, `${presses} presses of Tab to reach "One pick" (42 before the radio group and the skip link)`);
  // The skip link is the first stop; following it, the next Tab is "One pick".
  await toTop(page);
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.textContent), 'Skip to the controls');
  await page.keyboard.press('Enter');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'btn-pick');
  ctx.figures.tabs_to_one_pick_by_skip_link = 2;
}));

test('the objects are one radio group: the arrow keys choose the next object', () => withPage(ctx, async ({ page }) => {
  await chooseObject(page, 'mug');
  const radios = page.locator('#object-grid [role="radio"]');
  assert.equal(await page.locator('#object-grid [role="radio"][tabindex="0"]').count(), 1, 'one Tab stop for the group');
  assert.equal(await page.getAttribute('#object-grid [role="radio"][tabindex="0"]', 'data-id'), 'mug');
  const ids = await radios.evaluateAll((els) => els.map((e) => e.dataset.id));
  const next = ids[(ids.indexOf('mug') + 1) % ids.length];
  const n = await page.evaluate(() => window.__demo.sessions);
  await page.focus('#object-grid [data-id="mug"]');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction((k) => window.__demo.sessions > k, n, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.__demo.state.object.id), next);
  assert.equal(await page.getAttribute(`#object-grid [data-id="${next}"]`, 'aria-checked'), 'true');
  assert.equal(await page.evaluate(() => document.activeElement.dataset.id), next);
}));
