// Text and DOM builders of the oracle maps' panels: the truth panel of the learning view, the race and the
// comparison. Each takes plain data from the page's state (state.js) and returns elements or text.

import { row } from '../ui/build.js';
import { training, objectsWithMaps } from '../state.js';

// ---------------------------------------------------------------- the truth (oracle maps)

const pct = (rate) => `${Math.round(rate * 100)} %`;

/**
 * A sentence on which objects have oracle maps (`index`: [{object, file}], null while it has not come;
 * `objects`: the catalog).
 */
export function mapsNote(index, objects) {
  if (!index) return 'Looking for the oracle maps…';
  const names = objectsWithMaps(index, objects).map((o) => o.name);
  if (!names.length) return 'No oracle maps are served with this page (data/oracle/ of the repository is empty).';
  if (names.length === objects.length) return `Every one of the ${objects.length} objects has an oracle map.`;
  return `Oracle maps exist for ${names.length} of the ${objects.length} objects: ${names.join(', ')}.`;
}

/** Why the truth panel has no map for object `o`. */
export function noMapText(o, oracle, objects) {
  if (oracle.error) return `The oracle maps could not be listed: ${oracle.error}`;
  if (!oracle.index) return 'Looking for the oracle maps…';
  return `There is no oracle map of the ${o.name.toLowerCase()} yet, so its truth cannot be shown. ` + mapsNote(oracle.index, objects);
}

/** Where a map came from: its trials and seed, and the `grasp-bandit` version that wrote it where the file says. */
function provenance(truth) {
  const p = truth.produced_by;
  const trials = truth.trials_per_arm ? `${truth.trials_per_arm} simulated picks per arm` : 'simulated picks';
  const seed = truth.seed != null ? `, seed ${truth.seed}` : '';
  const by = p?.version ? `, by grasp-bandit ${p.version} (${p.command ?? 'oracle'})` : '; the file does not say which version wrote it';
  return `Measured with ${trials}${seed}${by}.`;
}

/**
 * The lines under the truth map of learning session `s`: the true rate of the prior's grasp, of the learned
 * grasp (once there is one) and of the best grasp, and where the map came from.
 */
export function truthSummary(truth, s, grid) {
  const at = (arm) => {
    const { ix, iy, orientation } = grid.cell(arm);
    return `arm ${arm} (cell ${ix}, ${iy}, ${grid.degrees(orientation)}°)`;
  };
  const line = (label, arm, note = '') => {
    const p = document.createElement('p');
    p.append(`${label} ${at(arm)}: true success rate `);
    const b = document.createElement('b');
    b.textContent = truth.covered[arm] ? pct(truth.rates[arm]) : 'not measured';
    p.append(b, note);
    return p;
  };
  const out = [line("The prior's favourite grasp", s.scan.bestArm)];
  if (s.decision) out.push(line(`The grasp learning ${s.decision.kind === 'accepted' ? 'accepted' : 'returned'}`, s.decision.arm, ` after ${training(s).picks} picks.`));
  else out.push(Object.assign(document.createElement('p'), { textContent: 'Learning has not decided yet: its grasp is marked here once it has.' }));
  out.push(line('The best grasp in the map', truth.best_arm, ` (${truth.arms} arms measured).`));
  const note = document.createElement('p');
  note.className = 'small';
  note.textContent = provenance(truth);
  out.push(note);
  return out;
}

/** What the truth map shows of one arm (hover or tap). */
export function truthArmDescription(arm, truth, s, grid) {
  const { ix, iy, orientation } = grid.cell(arm);
  const rate = truth.covered[arm] ? truth.rates[arm].toFixed(2) : 'not measured';
  const tried = s ? `, prior ${s.scan.prior[arm].toFixed(2)}, S ${s.arms.S[arm]} F ${s.arms.F[arm]}` : '';
  return `arm ${arm}: cell (${ix}, ${iy}), ${grid.degrees(orientation)}°, true rate ${rate}${tried}`;
}

// ---------------------------------------------------------------- race

/** `<option>`s of the objects that have an oracle map, in catalog order. */
export function mapOptions(index, objects) {
  return objectsWithMaps(index, objects).map((o) => {
    const opt = document.createElement('option');
    opt.value = o.id;
    opt.textContent = o.name;
    return opt;
  });
}

/** The race's line once it is open: object, run, seed. */
export function raceNote(race, objects) {
  const name = objects.find((o) => o.id === race.object)?.name ?? race.object;
  return `${name}, run ${race.run} of seed ${race.config.seed}: both algorithms start from the prior of its scan.`;
}

/** One lane's line: picks so far, successes, and how it ended. */
export function laneSummary(lane) {
  const last = lane.curve[lane.curve.length - 1];
  const d = lane.decision;
  return `${last[0]} picks, ${last[1]} successes` + (d ? ` — ${d.kind}, arm ${d.arm}` : '');
}

/**
 * The race's verdict: who won (state.js raceWinner) and each lane's learned grasp with its true rate and
 * training picks. `names`: algorithm id -> label.
 */
export function raceVerdict(race, winner, names) {
  const head = document.createElement('p');
  head.className = 'big';
  head.textContent = winner ? `${names[winner.algorithm]} wins.` : 'A draw: the same true success rate in as many picks.';
  const t = document.createElement('table');
  t.append(row(['', 'learned arm', 'true rate', 'training picks', 'Prior', 'Marginal'], { tag: 'th' }));
  for (const l of race.lanes) {
    const r = l.result;
    const tr = row([names[l.algorithm], r.decision.arm, pct(r.learned_rate), r.training[1], `${r.prior[0]} / ${r.prior[1]}`, `${r.marginal[0]} / ${r.marginal[1]}`]);
    if (l === winner) tr.className = 'winner';
    t.append(tr);
  }
  return [head, t];
}

// ---------------------------------------------------------------- comparison

/** The rows of the comparison's table (the core's oracle bandit report). */
export function compareRows(report, names) {
  const pm = (e, d) => `${e.mean.toFixed(d)} ± ${e.half_width.toFixed(d)}`;
  return report.algorithms.map((a) => row([
    names[a.algorithm] ?? a.algorithm, pm(a.learned_rate, 3), pm(a.training_picks, 1), pm(a.regret, 3),
    pct(a.accepted), a.versus_baseline ? `${signed(a.versus_baseline.learned_rate.mean, 3)} ± ${a.versus_baseline.learned_rate.half_width.toFixed(3)}` : '–',
    a.versus_baseline ? `${signed(a.versus_baseline.training_picks.mean, 1)} ± ${a.versus_baseline.training_picks.half_width.toFixed(1)}` : '–',
  ]));
}

const signed = (v, d) => `${v >= 0 ? '+' : '−'}${Math.abs(v).toFixed(d)}`;

/** The line under the comparison: objects, runs, the baseline of the differences, and the two reference rates. */
export function compareNote(report, objects, algorithmNames) {
  const names = report.objects.map((o) => objects.find((x) => x.id === o.id)?.name ?? o.id);
  const which = names.length === objects.length ? `All ${names.length} objects` : `${names.length} objects (${names.join(', ')})`;
  const first = report.algorithms[0].algorithm;
  return `${which}, ${report.config.runs} runs each, seed ${report.config.seed}; ` +
    `differences are paired against ${algorithmNames[first] ?? first}, run by run. ` +
    `Without learning (the prior's grasp) the true success rate is ${report.prior_rate.toFixed(3)}; a learner that always ` +
    `found the best arm would reach ${report.best_rate.toFixed(3)}.`;
}

