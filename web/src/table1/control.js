// The Table 1 view's controller: the paper's protocol over the chosen objects (all 30 by default), one core
// `evaluateObject` per object spread over the worker pool, run wide (one worker per core: the page only draws
// rows meanwhile), in the paper's order; after each row the worker that made it asks the core for the table of
// the rows so far (`table1Report`: the CLI's block order, totals, block rates and agreement counts). Stop lets
// the objects under way finish and keeps every finished row. The downloads (export.js) are the CLI's JSON
// document and a CSV of its rows.

import { OP } from '../pool/protocol.js';
import { table1State, table1Progress } from '../state.js';
import { table1Document, table1Csv, table1Command } from './export.js';
import { describeChanges } from '../whatif/settings.js';
import { $ } from '../ui/dom.js';

/** The controller over `app` ({state, pool, demo, surfaces, refresh, whatIf}). */
export function createTable1(app) {
  const { state, pool, demo, surfaces, refresh } = app;
  const draw = () => surfaces.table1?.draw(state.table1, state.core);

  /**
   * The session config the view's fields ask for (the core's defaults for everything they leave out), with
   * the "what if" panel's changed settings when there are (whatif/; the view marks them).
   */
  const config = () => ({
    algorithm: $('t1-algorithm').value,
    params: state.core.defaults.session.params,
    seed: Number($('t1-seed').value),
    ...app.whatIf.patch(),
  });

  async function run() {
    if (state.table1?.running) return;
    const objects = surfaces.table1.chosenObjects();
    const t = (state.table1 = table1State(config(), objects));
    t.whatIf = describeChanges(state.whatIf.values, [...state.core.overrides, ...state.core.settings]);
    if (!objects.length) {
      t.running = false;
      t.error = 'Choose at least one object.';
      refresh();
      draw();
      return;
    }
    t.started_ms = performance.now();
    refresh();
    draw();
    const tasks = objects.map((object) => ({ op: OP.evaluate, args: { config: { ...t.config, object } } }));
    try {
      const { workers } = await pool.map(tasks, {
        wide: true,
        stopped: () => t.stopping,
        onResult: async (i, row, call) => {
          t.rows[row.id] = row;
          t.elapsed_ms = performance.now() - t.started_ms;
          t.report = await call(OP.table1Report, { rows: Object.values(t.rows), config: t.config });
          // Over one seed the CLI's rates have no interval; the totals' pooled counts get the core's Wilson one.
          const tot = t.report.totals;
          t.intervals = await call(OP.rateIntervals, { counts: [tot.prior, tot.training, tot.marginal, tot.paper_prior, tot.paper_training, tot.paper_marginal] });
          draw();
        },
      });
      t.workers = workers;
    } catch (e) {
      t.error = `Table 1 failed: ${e.message}`;
    }
    t.running = false;
    t.elapsed_ms = performance.now() - t.started_ms;
    // Read by the e2e test and scripts/bench-demo.mjs.
    demo.table1 = { ...table1Progress(t), ms: t.elapsed_ms, workers: t.workers, stopped: t.stopping };
    refresh();
    draw();
  }

  function stop() {
    if (!state.table1?.running) return;
    state.table1.stopping = true;
    refresh();
    draw();
  }

  /** Offers `text` as a file `name` of type `type` (a link to a Blob: nothing leaves the page). */
  function download(name, type, text) {
    const url = URL.createObjectURL(new Blob([text], { type }));
    const a = Object.assign(document.createElement('a'), { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  const fileName = (ext) => `table1-${state.table1.config.algorithm}-seed${state.table1.config.seed}.${ext}`;

  function wire() {
    const b = app.buttons;
    b.table1Run.addEventListener('click', run);
    b.table1Stop.addEventListener('click', stop);
    $('btn-t1-all').addEventListener('click', () => surfaces.table1.all?.(true));
    $('btn-t1-none').addEventListener('click', () => surfaces.table1.all?.(false));
    b.table1Json.addEventListener('click', () =>
      download(fileName('json'), 'application/json', `${JSON.stringify(table1Document(state.table1, state.core, state.objects), null, 2)}\n`));
    b.table1Csv.addEventListener('click', () => download(fileName('csv'), 'text/csv', table1Csv(state.table1.report)));
    for (const id of ['t1-algorithm', 't1-seed']) $(id).addEventListener('change', showCommand);
  }

  /** The command line for the fields and the what-if as they are now (shown when the view is). */
  const showCommand = () => surfaces.table1.showCommand(table1Command(config(), surfaces.table1.chosenObjects(), state.objects));

  /** The view's fields at the core's defaults, once the core and the catalog have loaded. */
  function setup() {
    surfaces.table1.setup(state.core, state.objects, showCommand);
    showCommand();
  }

  /** The view shown: its table and the command for the present fields and what-if. */
  const shown = () => { showCommand(); draw(); };

  return { wire, setup, run, stop, draw, shown, config };
}
