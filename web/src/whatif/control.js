// The "what if" panel's controller: a changed field restarts the learning session on the new settings (the
// core's LearningSession takes the partial trial settings and the object override) and runs the batch at the
// arm under study, the paper's settings beside the changed ones, on the worker pool; "Back to the paper's
// settings" undoes every change; the address carries the what-if (`#what-if?object=ruler&seed=2&mass_factor=3`)
// so that a teacher can link to it. The fields come from the core's tables (trialSettingsTable(),
// objectOverrideTable()); the core checks every value and its refusal is said in the panel's line.

import { OP } from '../pool/protocol.js';
import { configPatch, describeChanges, isDefault, paperConfig, parseValue, whatIfAddress, whatIfAt, WHAT_IF } from './settings.js';
import { $ } from '../ui/dom.js';

/** The controller over `app` ({state, pool, demo, surfaces, refresh, serial, learn}). */
export function createWhatIf(app) {
  const { state, pool, demo, surfaces, refresh, serial } = app;
  const w = state.whatIf;
  const rows = () => [...state.core.overrides, ...state.core.settings];

  /** The partial config of the changed settings ({trial, object_override}, each only if changed). */
  const patch = () => configPatch(w.values, state.core.settings, state.core.overrides);

  /** The arm under study: the one clicked on the map, else the last tried, else the one kept from before a restart, else the prior's favourite. */
  function armUnderStudy() {
    const s = state.session;
    return s?.shown?.arm ?? s?.latest ?? w.arm ?? s?.scan.bestArm ?? null;
  }

  /** Field `name` changed to `text`: a new session on the new settings, the batch, the address. */
  async function change(name, text) {
    const row = rows().find((r) => r.name === name);
    const value = parseValue(row, text);
    if (isDefault(row, value)) delete w.values[name];
    else w.values[name] = value;
    await restart({ address: true });
  }

  /** Every field back at the paper's value. */
  async function reset() {
    w.values = {};
    await restart({ address: true });
  }

  /**
   * Reopens the session on the changed settings (the arm under study kept), then the batch at that arm. A
   * value the core refuses leaves no session: the panel's line and the status line say which field and why.
   */
  async function restart({ address }) {
    w.arm = armUnderStudy();
    surfaces.whatif.show(w.values);
    if (address) writeAddress();
    await serial(() => app.learn.openSession());
    if (!state.session) {
      surfaces.whatif.note(`Not started: ${$('status').textContent}`, true);
      return;
    }
    surfaces.whatif.note('');
    await compare();
  }

  /**
   * The batch: `what_if_picks` (the core's protocolInfo) picks at the arm under study under the paper's
   * settings and under the changed ones, one task each on the worker pool (the same pick seeds on both sides:
   * the core seeds a check pick from the session seed, the arm and the pick number), each with the core's 95 %
   * interval of its rate. `at`: the arm to study (a tour step's), else the arm under study.
   */
  async function compare(at = null) {
    const s = state.session;
    const arm = at ?? armUnderStudy();
    if (!s || arm == null || w.batch?.running) return;
    const picks = state.core.protocol.what_if_picks;
    const changed = Object.keys(w.values).length > 0;
    w.arm = arm;
    w.batch = { running: true, arm, picks };
    surfaces.whatif.batch(w.batch);
    refresh();
    const t0 = performance.now();
    // The session's own config first: worker 0, which holds that session, takes the first task without a new scan.
    const configs = changed ? [s.config, paperConfig(s.config)] : [s.config];
    try {
      const { results, workers } = await pool.map(configs.map((config) => ({ op: OP.rateBatch, args: { config, arm, picks } })), { wide: true });
      w.batch = { arm, picks, paper: results[results.length - 1], changed: changed ? results[0] : null, changes: describeChanges(w.values, rows()), workers, ms: performance.now() - t0 };
    } catch (e) {
      w.batch = { arm, picks, error: e.message };
    }
    // Read by the e2e tests.
    demo.whatIf = { values: { ...w.values }, config: s.config, batch: w.batch };
    surfaces.whatif.batch(w.batch);
    refresh();
  }

  /** The address of the present what-if (none when nothing is changed), without a new history entry. */
  function writeAddress() {
    const s = state.session ?? { config: app.learn.sessionConfig() };
    const hash = Object.keys(w.values).length ? whatIfAddress({ object: s.config.object, seed: s.config.seed, arm: w.arm }, w.values) : '';
    history.replaceState(null, '', hash || location.pathname + location.search);
  }

  /**
   * The what-if the address names, if any (`#what-if?...`): its values set in the fields, its object and seed
   * returned for the first session, its arm kept as the arm under study. Names no table has are said.
   */
  function fromAddress() {
    const a = whatIfAt(location.hash, rows());
    if (!a) return null;
    w.values = a.values;
    w.arm = Number.isInteger(a.arm) ? a.arm : null;
    if (a.seed != null && Number.isFinite(a.seed)) $('seed').value = String(a.seed);
    surfaces.whatif.show(w.values);
    if (a.unknown.length) surfaces.whatif.note(`The address names settings the core does not have: ${a.unknown.join(', ')} (left at the paper's).`, true);
    return a;
  }

  /** A what-if address opened while the page runs: the settings, object and seed it names, and the batch. */
  async function followAddress() {
    if (!location.hash.startsWith(WHAT_IF)) return;
    const a = fromAddress();
    const o = state.objects.find((x) => x.id === a.object);
    if (o && o.id !== state.object?.id) await serial(() => app.learn.chooseObject(o));
    else await serial(() => app.learn.openSession());
    // Choosing an object forgets the arm under study of the one before: the address's is this object's.
    w.arm = Number.isInteger(a.arm) ? a.arm : null;
    if (state.session) await compare();
  }

  /**
   * Sets the what-if to `values` (a tour step's) without touching the address; the caller opens the session.
   * `arm` is kept as the arm under study.
   */
  function set(values, arm = null) {
    w.values = { ...values };
    w.arm = arm;
    w.batch = null;
    surfaces.whatif.show(w.values);
    surfaces.whatif.batch(null);
  }

  function setup() {
    surfaces.whatif.setup(state.core.settings, state.core.overrides, (name, text) => change(name, text));
    surfaces.whatif.show(w.values);
  }

  function wire() {
    app.buttons.whatIfCompare.addEventListener('click', () => serial(() => compare()));
    app.buttons.whatIfReset.addEventListener('click', reset);
    window.addEventListener('hashchange', followAddress);
  }

  return { wire, setup, fromAddress, followAddress, compare, reset, set, patch, armUnderStudy };
}
