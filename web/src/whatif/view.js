// The "what if" panel's drawing: one field per row of the core's tables (the trial settings and the object
// override), each with the paper's value marked beside it and its meaning and basis shown on hover and on
// focus; changed fields marked; and the batch at the arm under study, the paper's settings beside the changed
// ones, each a rate with its 95 % interval. It reads what it is given (state.js `whatIf`, the core's rows).

import { isDefault, valueText } from './settings.js';

const BASIS = { sourced: 'sourced', assumed: 'assumed (no source gives it)', numerical: 'a setting of the simulation' };

const percent = (x) => `${Math.round(x * 100)} %`;

export class WhatIfView {
  constructor(doc = document) {
    const $ = (id) => doc.getElementById(id);
    this.el = { fields: $('whatif-fields'), hint: $('whatif-hint'), batch: $('whatif-batch'), title: $('whatif-title'), note: $('whatif-note'), box: $('whatif-box') };
    /** The input or select of each row, by name. */
    this.inputs = new Map();
    this.rows = [];
  }

  /** One field per row (`trialRows` then `overrideRows`); `onChange(name, text)` when one is changed. */
  setup(trialRows, overrideRows, onChange) {
    const rows = [...overrideRows.map((r) => ({ ...r, basis: 'what_if', allowed: `${r.lo} to ${r.hi}` })), ...trialRows];
    this.rows = rows;
    this.el.fields.replaceChildren(...rows.map((row) => this.field(row, onChange)));
  }

  field(row, onChange) {
    const id = `wi-${row.name.replace(/\W/g, '_')}`;
    const wrap = Object.assign(document.createElement('div'), { className: 'whatif-field' });
    wrap.dataset.setting = row.name;
    wrap.dataset.basis = row.basis;
    const label = Object.assign(document.createElement('label'), { htmlFor: id, textContent: row.name });
    if (row.unit) label.append(Object.assign(document.createElement('span'), { className: 'small', textContent: ` (${row.unit})` }));
    let input;
    if (row.values) {
      input = document.createElement('select');
      input.replaceChildren(...row.values.map((v) => new Option(String(v), String(v))));
    } else {
      input = Object.assign(document.createElement('input'), { type: 'number', step: 'any' });
    }
    input.id = id;
    input.dataset.setting = row.name;
    input.value = valueText(row.default);
    const about = `${row.meaning}. Allowed: ${row.allowed}. ${row.basis === 'what_if' ? 'A what-if of the object, not the paper\'s' : `The value is ${BASIS[row.basis] ?? row.basis}`}.`;
    const mark = Object.assign(document.createElement('span'), { id: `${id}-paper`, className: 'small whatif-paper', textContent: `paper's: ${valueText(row.default)}` });
    const described = Object.assign(document.createElement('span'), { id: `${id}-about`, className: 'visually-hidden', textContent: about });
    input.setAttribute('aria-describedby', `${id}-paper ${id}-about`);
    wrap.title = about;
    const show = () => { this.el.hint.textContent = `${row.name}: ${about}`; };
    input.addEventListener('focus', show);
    wrap.addEventListener('pointerenter', show);
    input.addEventListener('change', () => onChange(row.name, input.value));
    this.inputs.set(row.name, input);
    wrap.append(label, input, mark, described);
    return wrap;
  }

  /** Every field at `values` (the changed ones; the others at the paper's), the changed ones marked. */
  show(values) {
    for (const row of this.rows) {
      const input = this.inputs.get(row.name);
      const changed = Object.hasOwn(values, row.name) && !isDefault(row, values[row.name]);
      input.value = valueText(changed ? values[row.name] : row.default);
      input.parentElement.classList.toggle('changed', changed);
    }
    const n = Object.keys(values).length;
    this.el.title.textContent = n ? `(${n} changed: not the paper's settings)` : "(the paper's settings)";
    if (n) this.el.box.open = true;
  }

  /** The panel's line: what it is doing or why it could not. */
  note(text, error = false) {
    this.el.note.textContent = text;
    this.el.note.classList.toggle('error', error);
  }

  /**
   * The batch `batch` (state.js `whatIf.batch`): null before any, {running, arm}, {error}, or {arm, picks,
   * paper, changed (null when nothing is changed), changes (in words)}, each side {successes, picks, interval}.
   */
  batch(batch) {
    const el = this.el.batch;
    if (!batch) { el.replaceChildren(); return; }
    if (batch.running) { el.textContent = `Picking arm ${batch.arm} ${batch.picks} times under each setting…`; return; }
    if (batch.error) { el.textContent = `The batch failed: ${batch.error}`; return; }
    const sides = [["The paper's settings", batch.paper], [`Changed: ${batch.changes}`, batch.changed]].filter(([, c]) => c);
    const head = Object.assign(document.createElement('p'), { className: 'small', textContent: `Arm ${batch.arm}, ${batch.picks} picks each, the same pick seeds on both sides:` });
    el.replaceChildren(head, ...sides.map(([label, c]) => bar(label, c)));
    el.dataset.arm = String(batch.arm);
  }
}

/** One side of the batch: its label, `s of n (rate, 95 % interval lo-hi)`, and a bar with the interval drawn over it. */
function bar(label, c) {
  const { rate, low, high } = c.interval;
  const div = Object.assign(document.createElement('div'), { className: 'whatif-side' });
  div.dataset.count = `${c.successes}/${c.picks}`;
  const text = Object.assign(document.createElement('p'), { textContent: `${label}: ${c.successes} of ${c.picks} held (${percent(rate)}; 95 % interval ${percent(low)} to ${percent(high)})` });
  const track = Object.assign(document.createElement('div'), { className: 'whatif-track' });
  track.setAttribute('aria-hidden', 'true');
  const fill = Object.assign(document.createElement('i'), { className: 'fill' });
  fill.style.width = `${rate * 100}%`;
  const ci = Object.assign(document.createElement('i'), { className: 'ci' });
  ci.style.left = `${low * 100}%`;
  ci.style.width = `${(high - low) * 100}%`;
  track.append(fill, ci);
  div.append(text, track);
  return div;
}
