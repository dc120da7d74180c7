// Replays every step of the demo's tour (web/src/tour/steps.js) in the npm package under Node, as the page plays
// it (the same LearningSession, config and picks), and prints what each run gives: the picks with their arm,
// cell, outcome and failure reason, the decision, and whether it matches the step's `expect`. Use it to
// write a step's `here` caption from what the simulator does, and after a change of the physics to see
// which captions to rewrite. A what-if step (one with `whatIf`) runs on its changed settings and then, as the
// page's panel does, picks its cell under the paper's settings and under the step's. Usage: node scripts/tour-check.mjs [--pkg DIR] [--step ID] [--json]
// Needs pkg/ (scripts/build-pkg.sh). Exit code 1 if a step's run no longer gives its `expect`.

import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { pathToFileURL } from 'node:url';

const ROOT = resolve(import.meta.dirname, '..');
const { values: opt } = parseArgs({ options: { pkg: { type: 'string', default: join(ROOT, 'pkg') }, step: { type: 'string' }, json: { type: 'boolean' } } });
const core = await import(pathToFileURL(join(resolve(opt.pkg), 'node.mjs')).href);
const { STEPS } = await import(pathToFileURL(join(ROOT, 'web', 'src', 'tour', 'steps.js')).href);
const { configPatch, paperConfig } = await import(pathToFileURL(join(ROOT, 'web', 'src', 'whatif', 'settings.js')).href);

const defaults = core.configDefaults().session;
const trialRows = core.trialSettingsTable(), overrideRows = core.objectOverrideTable();
const whatIfPicks = core.protocolInfo().what_if_picks;

/**
 * A what-if step's second run, as the page's panel makes it: `what_if_picks` check picks (the Prior round) at
 * the step's cell under the paper's settings and under the step's: {arm, paper, changed} as [successes, picks].
 */
function whatIfBatch(step, config) {
  const [ix, iy, orientation] = step.whatIf.cell;
  const arm = core.graspToArm(ix, iy, orientation);
  const count = (c) => {
    const s = new core.LearningSession(c);
    try { return [...s.checkArm(arm, whatIfPicks, false)]; } finally { s.free(); }
  };
  return { arm, paper: count(paperConfig(config)), changed: count(config) };
}
const out = [];
let stale = 0;
for (const step of STEPS.filter((s) => !opt.step || s.id === opt.step)) {
  const config = { object: step.object, algorithm: step.algorithm ?? defaults.algorithm, seed: step.seed, ...configPatch(step.whatIf?.values ?? {}, trialRows, overrideRows) };
  const session = new core.LearningSession(config);
  const picks = [];
  try {
    const budget = step.picks === 'decision' ? Infinity : step.picks;
    for (let e; picks.length < budget && (e = session.step(false));) {
      picks.push({ arm: e.arm, cell: [e.cell.ix, e.cell.iy, e.cell.orientation], success: e.record.success, stage: e.record.stage, reason: e.record.reason ?? null, prior: +e.prior.toFixed(3) });
    }
    const [successes, n] = session.training();
    const decision = session.decision() ?? null;
    const expected = step.expect;
    const batch = step.whatIf ? whatIfBatch(step, config) : null;
    const sameBatch = !expected.batch || (JSON.stringify([batch.paper, batch.changed]) === JSON.stringify([expected.batch.paper, expected.batch.changed]));
    const same = (!expected.decision || expected.decision === decision?.kind) && (!expected.training || (expected.training[0] === successes && expected.training[1] === n)) && sameBatch;
    if (!same) stale += 1;
    const check = decision ? core.evaluateObject(config) : null;
    out.push({ step: step.id, config, prior_best_arm: session.priorBestArm(), decision, training: [successes, n], matches_expect: same, prior_column: check?.prior, marginal_column: check?.marginal, what_if: batch, picks });
  } finally {
    session.free();
  }
}

if (opt.json) console.log(JSON.stringify(out, null, 2));
else {
  for (const r of out) {
    const reasons = {};
    for (const p of r.picks) if (!p.success) reasons[`${p.stage}: ${p.reason}`] = (reasons[`${p.stage}: ${p.reason}`] ?? 0) + 1;
    console.log(`${r.step}: ${r.config.object} seed ${r.config.seed} ${r.config.algorithm}; prior's arm ${r.prior_best_arm}; ` +
      `${r.decision ? `${r.decision.kind} arm ${r.decision.arm}` : 'no decision'} after ${r.training[1]} picks (${r.training[0]} successes)` +
      `${r.prior_column ? `; Prior ${r.prior_column.join('/')}, Marginal ${r.marginal_column.join('/')}` : ''}; ` +
      `failures ${JSON.stringify(reasons)}; ` +
      `${r.what_if ? `what-if at arm ${r.what_if.arm}: ${r.what_if.paper.join('/')} with the paper's settings, ${r.what_if.changed.join('/')} with the step's; ` : ''}` +
      `${r.matches_expect ? 'as the step expects' : 'DIFFERS from the step\'s expect'}`);
  }
}
process.exit(stale ? 1 : 0);
