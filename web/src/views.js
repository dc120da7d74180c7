// DOM builders: each takes plain data from the page's state (state.js) and returns elements or text, or
// fills one element. No state of their own, no worker calls; canvases are drawn by maps.js and chart.js.

import { degrees } from './grid.js';
import { armState, training, objectsWithMaps } from './state.js';

/** Seconds one pick takes on the real robot (the paper's figure, used for the explanatory text only). */
const REAL_PICK_S = 90;

/** A table cell (`td` or `th`) holding `text`. */
export function cell(text, tag = 'td') {
  const c = document.createElement(tag);
  c.textContent = String(text);
  return c;
}

/** A table row of `cells` (strings or numbers); `classes[i]` is the class of cell i. */
export function row(cells, { tag = 'td', classes = {} } = {}) {
  const tr = document.createElement('tr');
  cells.forEach((text, i) => {
    const c = cell(text, tag);
    if (classes[i]) c.className = classes[i];
    tr.append(c);
  });
  return tr;
}

/** Fills the page's `[data-protocol]` texts from the core's Table 1 constants (`protocolInfo()`: check_picks). */
export function showProtocol(root, protocol) {
  for (const el of root.querySelectorAll('[data-protocol]')) el.textContent = String(protocol[el.dataset.protocol]);
}

/** Fills the page's `[data-grid]` texts and limits from the core's grid, so no size is written in the HTML twice. */
export function showGrid(root, grid) {
  const values = {
    cells: grid.cells,
    orientations: grid.orientations,
    arms: grid.armCount,
    cell_cm: Math.round(grid.cellSize_m * 100),
    hours: Math.round((grid.armCount * REAL_PICK_S) / 3600),
  };
  for (const el of root.querySelectorAll('[data-grid]')) el.textContent = String(values[el.dataset.grid]);
  for (const el of root.querySelectorAll('[data-grid-max]')) el.max = String(values[el.dataset.gridMax]);
}

/** Sets every control's `disabled` and label from `controls()` (state.js); `buttons` by the same names. */
export function applyControls(buttons, controls) {
  for (const [name, c] of Object.entries(controls)) {
    const b = buttons[name];
    b.disabled = c.disabled;
    if (c.label !== undefined) b.textContent = c.label;
  }
}

// ---------------------------------------------------------------- objects

/** One button per catalog object; `onChoose(object)` on click. */
export function objectButtons(objects, onChoose) {
  return objects.map((o) => {
    const b = document.createElement('button');
    b.textContent = o.name;
    b.dataset.id = o.id;
    b.setAttribute('aria-pressed', 'false');
    if (o.transparent_parts > 0) {
      b.classList.add('poor-ir');
      b.title = 'has parts the IR sensor cannot see';
    }
    b.addEventListener('click', () => onChoose(o));
    return b;
  });
}

/** Marks the button of object `id` pressed in `container`. */
export function markChosen(container, id) {
  for (const b of container.children) b.setAttribute('aria-pressed', String(b.dataset.id === id));
}

/** A line about a catalog object: mass, parts, material, what IR cannot see, and its description. */
export function objectSummary(o) {
  const unseen = o.transparent_parts;
  return `${o.name}: ${(o.mass_kg * 1000).toFixed(0)} g, ${o.parts} part${o.parts === 1 ? '' : 's'}` +
    (o.material ? `, ${o.material}` : '') + (unseen ? `, ${unseen} invisible to IR` : '') +
    (o.description ? `. ${o.description[0].toUpperCase()}${o.description.slice(1)}` : '');
}

// ---------------------------------------------------------------- learning

/** The rows of the core's policy table (successes S down, failures F across). */
export function policyRows({ table, rules }) {
  const head = row(['', ...table[0].map((_, f) => `F${f}`)], { tag: 'th' });
  return [head, ...table.map((verdicts, s) => {
    const tr = document.createElement('tr');
    tr.append(cell(`S${s}`, 'th'));
    verdicts.forEach((verdict, f) => {
      // The rule symbols of docs/bandit.md: A / a accept (rules 3 / 4), R / r reject (rules 5 / 2), . continue.
      const td = cell(rules ? rules[s][f] : verdict[0]);
      td.className = String(verdict);
      td.title = `S = ${s}, F = ${f}: ${verdict}`;
      tr.append(td);
    });
    return tr;
  })];
}

/** How a trial ended, in words. */
export function outcomeText(trial) {
  if (!trial) return '';
  return trial.success ? 'success: held through the shake, released' : `failure at ${trial.stage}: ${words(trial.reason)}`;
}

const words = (s) => String(s ?? '').replaceAll('_', ' ');

/** Where an arm grasps: `cell (ix, iy), d°` from the core's armToGrasp record. */
const where = (g) => `cell ${g.ix}, ${g.iy}, ${degrees(g.closing_rad)}°`;

/** The log's row for one pick (the worker's pick answer). */
export function logRow(pick) {
  const { grasp: g, trial: t } = pick;
  const result = t.success ? 'success' : 'failure';
  const how = (t.success ? 'held, released' : `${t.stage}: ${words(t.reason)}`) + (t.needs_reset ? ' (object moved: reset)' : '');
  return row([pick.pull, pick.arm, `${g.ix}, ${g.iy}`, degrees(g.closing_rad), result, how], {
    classes: { 4: t.success ? 'ok' : 'bad' },
  });
}

/** The line under the controls: picks so far and the decision, once there is one. */
export function sessionSummary(session, { picks, successes }) {
  const d = session.decision;
  return `${picks} picks, ${successes} successes` + (d ? ` — decision: ${d.kind} arm ${d.arm}` : '');
}

const DECISION_WORDS = {
  accepted: 'Accepted: the robot is confident this grasp is good.',
  exhausted: 'Every arm was rejected: the robot knows it cannot pick this object (it would ask for help).',
  budget: 'Budget used up: the best tried arm is returned.',
};

/** The result card of a decided session. */
export function resultCard(session, { picks, successes }) {
  const d = session.decision;
  const g = session.log.find((r) => r.arm === d.arm)?.grasp;
  const big = document.createElement('p');
  big.className = 'big';
  big.textContent = DECISION_WORDS[d.kind] || d.kind;
  const line = document.createElement('p');
  line.textContent = `Arm ${d.arm}${g ? ` (${where(g)})` : ''} after ${picks} picks with ${successes} successes.`;
  return [big, line];
}

/** The check card: the counts of the Prior vs Marginal check (state.js `check`). */
export function checkCard(check) {
  if (!check) return [];
  if (check.running) return [`Picking ${check.picks} times at each grasp…`];
  if (check.error) return [`Check failed: ${check.error}`];
  const t = document.createElement('table');
  t.append(row(['', 'arm', 'successes'], { tag: 'th' }));
  for (const [name, c] of [['Prior', check.prior], ['Marginal (learned)', check.marginal]]) {
    t.append(row([name, c.arm, `${c.successes} / ${c.picks}`]));
  }
  const note = document.createElement('p');
  note.className = 'small';
  note.textContent = `${(check.ms / 1000).toFixed(1)} s on ${check.workers} worker${check.workers === 1 ? '' : 's'}.`;
  return [t, note];
}

/** What the arm-state map shows of one arm (hover or tap). */
export function armDescription(arm, session, grid) {
  const { S, F, mean, score } = session.arms;
  const { ix, iy, orientation } = grid.cell(arm);
  // The core's posterior mean and the algorithm's own selection score.
  return `arm ${arm}: cell (${ix}, ${iy}), ${grid.degrees(orientation)}°, prior ${session.scan.prior[arm].toFixed(2)}, ` +
    `S ${S[arm]} F ${F[arm]}, mean ${mean[arm].toFixed(2)}, score ${score[arm].toFixed(3)}, ${armState(arm, session.arms)}`;
}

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

// ---------------------------------------------------------------- study

/** The rows of the study's results table (the core's study document). */
export function studyRows(doc) {
  const fmt = (v, d = 2) => (v == null ? '–' : Number(v).toFixed(d));
  return (doc.results || []).map((r) => row([r.algorithm, r.prior_quality ?? '–', r.budget ?? '–',
    fmt(r.mean_pulls, 1), fmt(r.pulls_ci95, 1), fmt(r.accuracy), fmt(r.mean_regret, 3)]));
}
