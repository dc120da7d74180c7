// The learning view's DOM builders: the policy table's rows, the log's rows, the lines and cards of a
// session (summary, result, check) and the arm map's hover text. Each takes plain data from the page's state
// (state.js) and returns elements or text.

import { cell, row } from '../ui/build.js';
import { degrees } from '../ui/grid.js';
import { armState } from '../state.js';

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
