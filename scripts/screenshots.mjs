// The screenshots of web/README.md, made from the page itself: the posterior panel after a few picks of the
// ruler, one step of the tour (the ruler's, played), the what-if panel (the ruler three times as heavy), and the Table 1 view run over every object at seed 1
// (minutes on two cores; --table1-objects a,b,c runs only those). Usage: node scripts/screenshots.mjs [--out DIR]
// (default web/screenshots/). Needs pkg/ (scripts/build-pkg.sh) and `npm ci` in web/; drives Debian's
// /usr/bin/chromium through playwright-core (tests/e2e/server.mjs).

import { mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { pathToFileURL } from 'node:url';
import { startServer, launchBrowser, openDemo, ROOT } from '../tests/e2e/server.mjs';

const { values: opt } = parseArgs({ options: { out: { type: 'string', default: join(ROOT, 'web', 'screenshots') }, 'table1-objects': { type: 'string' } } });
const out = resolve(opt.out);
mkdirSync(out, { recursive: true });
const server = await startServer();
const browser = await launchBrowser();
const fail = (message) => { throw new Error(message); };
try {
  // The posterior panel: the ruler at seed 2 (its prior's favourite fails), three picks.
  {
    const { page, context, loadError } = await openDemo(browser, server.page, { viewport: { width: 1400, height: 1000 } });
    if (loadError) fail(loadError);
    await page.selectOption('#speed', '0');
    const sessions = await page.evaluate(() => window.__demo.sessions);
    await page.$eval('#seed', (el) => { el.value = '2'; el.dispatchEvent(new Event('change')); });
    await page.waitForFunction((n) => window.__demo.sessions > n, sessions);
    for (let i = 1; i <= 3; i++) {
      await page.click('#btn-pick');
      await page.waitForFunction((n) => window.__demo.picks >= n && !document.getElementById('btn-pick').disabled, i, { timeout: 60000 });
    }
    await page.waitForTimeout(200);
    await page.locator('.armstate').screenshot({ path: join(out, 'arm-states.png') });
    await page.locator('#confidence-panel').screenshot({ path: join(out, 'posterior-panel.png') });
    await context.close();
  }
  // A tour step: the ruler's, played to its decision, with the 3D view's last pick.
  {
    const { page, context, loadError } = await openDemo(browser, `${server.page}#tour/ruler`, { viewport: { width: 1400, height: 1000 } });
    if (loadError) fail(loadError);
    await page.waitForFunction(() => /^Ready/.test(document.getElementById('tour-status').textContent), null, { timeout: 60000 });
    await page.selectOption('#speed', '0');
    await page.click('#btn-tour-play');
    await page.waitForFunction(() => window.__demo.tourPlayed >= 1, null, { timeout: 240000 });
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(300);
    await page.screenshot({ path: join(out, 'tour-step.png'), clip: { x: 0, y: 0, width: 1400, height: 1000 } });
    await context.close();
  }
  // The what-if panel: the ruler three times as heavy (the tour's what-if step), its batch at a grasp 7 cm from
  // the middle (cell 3, 10 across the ruler, the cell of physics_behaviour.rs), opened from its address.
  {
    const core = await import(pathToFileURL(join(ROOT, 'pkg', 'node.mjs')).href);
    const arm = core.graspToArm(3, 10, 2);
    const { page, context, loadError } = await openDemo(browser, `${server.page}#what-if?object=ruler&seed=2&arm=${arm}&mass_factor=3`, { viewport: { width: 1400, height: 1400 } });
    if (loadError) fail(loadError);
    await page.waitForFunction(() => window.__demo.whatIf && !window.__demo.whatIf.batch.running, null, { timeout: 240000 });
    await page.locator('aside.controls').first().screenshot({ path: join(out, 'whatif-panel.png') });
    await context.close();
  }
  // The Table 1 view, run to its end at seed 1.
  {
    const { page, context, loadError } = await openDemo(browser, server.page, { viewport: { width: 1400, height: 1000 } });
    if (loadError) fail(loadError);
    await page.click('#tab-table1');
    await page.fill('#t1-seed', '1');
    await page.dispatchEvent('#t1-seed', 'change');
    if (opt['table1-objects']) {
      await page.click('#t1-objects-box summary');
      await page.click('#btn-t1-none');
      for (const id of opt['table1-objects'].split(',')) await page.check(`#t1-objects input[value="${id}"]`);
      await page.click('#t1-objects-box summary');
    }
    await page.click('#btn-t1-run');
    await page.waitForFunction(() => window.__demo.table1 && !window.__demo.state.table1.running, null, { timeout: 3600000 });
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: join(out, 'table1-view.png'), fullPage: true });
    await context.close();
  }
  console.log(`screenshots in ${out}: arm-states.png, posterior-panel.png, tour-step.png, whatif-panel.png, table1-view.png`);
} finally {
  await browser.close();
  await server.stop();
}
