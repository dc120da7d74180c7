// The Table 1 view's drawing: its fields (algorithm, seed, the objects to run) at the core's defaults, the
// table in the paper's order and blocks with the paper's row beside each simulated one (rows fill in as they
// finish), the core's block rates and totals, the agreement counts, the progress bar with the time left, and
// the equivalent command line. It reads the state it is given (state.js table1State) and the core's facts.

import { cell, row } from '../ui/build.js';
import { table1Progress } from '../state.js';

const fraction = (c) => (c ? `${c[0]}/${c[1]}` : '–');

/** A mean with its 95 % interval as `grasp-bandit table1` prints it (`-` for none; no interval for one seed). */
export function meanInterval(m, decimals) {
  if (!m) return '–';
  const f = (x) => x.toFixed(decimals);
  return m.ci95 ? `${f(m.mean)} [${f(m.ci95[0])}, ${f(m.ci95[1])}]` : f(m.mean);
}

/** Minutes and seconds of `ms`. */
const clock = (ms) => {
  const s = Math.max(0, Math.round(ms / 1000));
  return s >= 60 ? `${Math.floor(s / 60)} min ${String(s % 60).padStart(2, '0')} s` : `${s} s`;
};

export class Table1View {
  constructor(doc = document) {
    const $ = (id) => doc.getElementById(id);
    this.el = {
      algorithm: $('t1-algorithm'), seed: $('t1-seed'), objects: $('t1-objects'), count: $('t1-objects-count'),
      progress: $('t1-progress'), status: $('t1-status'), command: $('t1-command'), body: $('t1-table').querySelector('tbody'),
      blocks: $('t1-blocks').querySelector('tbody'), agreement: $('t1-agreement'), view: $('view-table1'), whatIf: $('t1-whatif'),
    };
  }

  /** The fields at the core's defaults and one checkbox per object (all checked), in the paper's order. */
  setup(core, objects, onChange) {
    const { el } = this;
    el.algorithm.replaceChildren(...core.algorithms.map((a) => new Option(a.label, a.id)));
    el.algorithm.value = core.defaults.session.algorithm;
    el.seed.value = String(core.defaults.session.seed);
    el.objects.replaceChildren(...objects.map((o) => {
      const label = document.createElement('label');
      const box = Object.assign(document.createElement('input'), { type: 'checkbox', checked: true, value: o.id });
      box.addEventListener('change', () => { this.countChosen(); onChange(); });
      label.append(box, ` ${o.name}`);
      return label;
    }));
    this.all = (on) => { for (const b of el.objects.querySelectorAll('input')) b.checked = on; this.countChosen(); onChange(); };
    this.countChosen();
  }

  /** The catalog ids of the checked objects, in the paper's order. */
  chosenObjects() {
    return [...this.el.objects.querySelectorAll('input:checked')].map((b) => b.value);
  }

  countChosen() {
    const n = this.chosenObjects().length, of = this.el.objects.querySelectorAll('input').length;
    this.el.count.textContent = n === of ? `all ${of}` : `${n} of ${of}`;
  }

  showCommand(text) {
    this.el.command.textContent = text;
  }

  /** Everything of run `t` (null before the first) with the core's facts `core` (paper, protocol). */
  draw(t, core) {
    if (!core) return;
    this.status(t);
    this.table(t, core);
    this.summary(t, core);
  }

  /** The progress bar and the line under it: rows done, the time so far and the time left. */
  status(t) {
    const { el } = this;
    if (!t) { el.progress.value = 0; el.status.textContent = ''; el.whatIf.textContent = ''; return; }
    const { done, total } = table1Progress(t);
    el.progress.value = total ? done / total : 0;
    el.progress.setAttribute('aria-valuetext', `${done} of ${total} objects`);
    const left = done ? (t.elapsed_ms / done) * (total - done) : null;
    const workers = t.workers ? ` on ${t.workers} worker${t.workers === 1 ? '' : 's'}` : '';
    el.status.textContent = t.error ??
      (t.running ? `${done} of ${total} objects in ${clock(t.elapsed_ms)}` +
        (t.stopping ? '; stopping once the objects under way finish…' : left != null ? `, about ${clock(left)} left` : '; the first rows take a few seconds…') :
        `${done} of ${total} objects in ${clock(t.elapsed_ms)}${workers}${done < total ? ' (stopped)' : ''}.`);
    el.whatIf.textContent = t.whatIf ? `With the "what if" settings of the learning view, not the paper's: ${t.whatIf}.` : '';
    el.view.dataset.table1Done = !t.running && done ? String(done) : '';
  }

  /** One row per object of the paper's table, under the paper's block headings: the paper's counts, then ours. */
  table(t, core) {
    const headings = Object.fromEntries(core.protocol.blocks.map((b) => [b.block, b.heading]));
    const rows = [];
    let block = null;
    for (const p of core.paper) {
      if (p.block !== block) {
        block = p.block;
        const th = cell(`The paper's block: ${headings[block]}`, 'th');
        th.colSpan = 9;
        th.scope = 'colgroup';
        const tr = document.createElement('tr');
        tr.className = 'block';
        tr.append(th);
        rows.push(tr);
      }
      const r = t?.rows[p.id];
      const asked = !!t && t.objects.includes(p.id);
      const ours = r ? [fraction(r.prior), fraction(r.training), fraction(r.marginal),
        r.block === p.block ? `${headings[r.block]} (the paper's)` : headings[r.block], `${r.decision.kind} arm ${r.decision.arm}`] :
        [asked ? (t.running && !t.stopping ? '…' : 'not run') : '', '', '', '', ''];
      const tr = row([p.name, fraction(p.prior), fraction(p.training), fraction(p.marginal), ...ours], { classes: { 0: 'name' } });
      tr.dataset.id = p.id;
      if (r) tr.dataset.done = '1';
      rows.push(tr);
    }
    this.el.body.replaceChildren(...rows);
  }

  /** The core's block rates and totals (table1Report's over_seeds and totals) and its agreement counts. */
  summary(t, core) {
    const { el } = this;
    const report = t?.report;
    if (!report) { el.blocks.replaceChildren(); el.agreement.replaceChildren(); return; }
    const s = report.over_seeds, tot = report.totals;
    const headings = Object.fromEntries(core.protocol.blocks.map((b) => [b.block, b.heading]));
    const rate = (c) => (c[1] ? (c[0] / c[1]).toFixed(2) : '–');
    // The pooled count's 95 % interval (the core's Wilson interval, t.intervals), where it has come.
    const ci = (i) => { const x = t.intervals?.[i]; return x ? `; 95 % ${x.low.toFixed(2)} to ${x.high.toFixed(2)}` : ''; };
    el.blocks.replaceChildren(
      ...s.blocks.map((b) => row([headings[b.block], meanInterval(b.objects, 1), meanInterval(b.prior_rate, 2), meanInterval(b.training_rate, 2), meanInterval(b.marginal_rate, 2)])),
      row(['Total (simulated)', report.objects.length, `${meanInterval(s.prior_rate, 2)} (${fraction(tot.prior)}${ci(0)})`,
        `${meanInterval(s.training_rate, 2)} (${fraction(tot.training)}${ci(1)})`, `${meanInterval(s.marginal_rate, 2)} (${fraction(tot.marginal)}${ci(2)})`], { classes: { 0: 'name' } }),
      row(["The paper's Baxter, same objects", '', `${rate(tot.paper_prior)} (${fraction(tot.paper_prior)}${ci(3)})`,
        `${rate(tot.paper_training)} (${fraction(tot.paper_training)}${ci(4)})`, `${rate(tot.paper_marginal)} (${fraction(tot.paper_marginal)}${ci(5)})`], { classes: { 0: 'name' } }),
    );
    const a = s.agreement, n = a.objects, picks = core.protocol.check_picks;
    const zero = a.marginal_zero_on_some_seed;
    el.agreement.replaceChildren(...[
      `In the paper's block: ${meanInterval(a.in_papers_block, 0)} of ${n}.`,
      `Marginal within ${core.protocol.marginal_tolerance} of the paper's: ${meanInterval(a.marginal_within_tolerance, 0)} of ${n}.`,
      `Prior neither 0/${picks} nor ${picks}/${picks}: ${meanInterval(a.prior_neither_none_nor_all, 0)} of ${n} (the paper's robot: ${a.paper_prior_neither_none_nor_all}).`,
      `At Marginal 0/${picks}: ${zero.length}${zero.length ? ` (${zero.join(', ')})` : ''} (the paper's robot: none).`,
    ].map((text) => Object.assign(document.createElement('li'), { textContent: text })));
  }
}
