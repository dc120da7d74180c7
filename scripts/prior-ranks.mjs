// For each object with an oracle map (data/oracle/), how the prior of a session's scan ranks the arms that
// hold: the rate of the prior's favourite arm, the mean rate of its ten favourites, how many inner arms hold
// 0.7 of the time or more and the prior rank of the first of them (rank 1: the favourite), and how many
// arms lie strictly between 0 and 1; at the end the shares of all inner arms that never, always and sometimes succeed. docs/table1.md's
// "what decides it" comes from it. Usage: node scripts/prior-ranks.mjs [SEED] (default 1, the maps' scan).
// Needs pkg/ (scripts/build-pkg.sh).
import { readFileSync, existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const ROOT = resolve(import.meta.dirname, '..');
const core = await import(pathToFileURL(join(ROOT, 'pkg', 'node.mjs')).href);
const seed = Number(process.argv[2] ?? 1);
const total = { never: 0, always: 0, between: 0 };
for (const o of core.objects()) {
  const path = join(ROOT, 'data', 'oracle', `${o.id}.json`);
  if (!existsSync(path)) continue;
  const map = JSON.parse(readFileSync(path, 'utf8'));
  const session = new core.LearningSession({ object: o.id, seed });
  const prior = session.prior();
  session.free();
  const rate = new Map(map.arms.map((a) => [a.arm, a.rate]));
  // The map's inner arms, best prior first (ties by arm id, as the bandit breaks them).
  const ranked = [...rate.keys()].sort((a, b) => prior[b] - prior[a] || a - b);
  const rates = [...rate.values()];
  const never = rates.filter((r) => r === 0).length;
  const always = rates.filter((r) => r === 1).length;
  total.never += never;
  total.always += always;
  total.between += rates.length - never - always;
  const good = ranked.filter((a) => rate.get(a) >= 0.7);
  const top10 = ranked.slice(0, 10).reduce((sum, a) => sum + rate.get(a), 0) / 10;
  const cell = (a) => { const g = core.armToGrasp(a); return `${a} (${g.ix}, ${g.iy}, ${g.orientation})`; };
  const first = good.length ? `rank ${ranked.indexOf(good[0]) + 1}, arm ${cell(good[0])}` : '-';
  console.log(`${o.id.padEnd(18)} favourite ${cell(ranked[0])} at ${rate.get(ranked[0]).toFixed(2)}; ten favourites ${top10.toFixed(2)}; ` +
    `${good.length} arms at 0.7 or more, the first at ${first}; ${rates.length - never - always} between 0 and 1`);
}
const n = total.never + total.always + total.between;
const pct = (k) => (100 * k / n).toFixed(1);
console.log(`inner arms ${n}: never ${pct(total.never)} %, always ${pct(total.always)} %, between ${pct(total.between)} %`);
