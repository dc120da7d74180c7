// The controller of the oracle maps: the truth panel of the learning view, and the view "Race on the truth"
// (the race of two algorithms and the comparison of all of them). It fetches maps and runs the race and the
// comparison in the workers, changes the page's state (state.js) and asks the views to draw it.

import { OP } from '../pool/protocol.js';
import { hasMap, raceState, recordRaceStep, raceOver } from '../state.js';
import * as text from './text.js';
import { $, onNextFrame, onPointer } from '../ui/dom.js';

/** The controller over `app` ({state, pool, demo, surfaces, refresh}). */
export function createTruth(app) {
  const { state, pool, demo, surfaces, refresh } = app;
  /** The race's worker: it keeps the race's sessions (worker 1, or worker 0 in a pool of one). */
  const raceWorker = pool.at(1);

  /** Asks the worker which objects have oracle maps; the truth panel, the race's objects and the notes follow. */
  async function loadMapIndex() {
    try {
      state.oracle.index = await pool.session(OP.oracleIndex);
    } catch (e) {
      state.oracle.error = e.message;
      state.oracle.index = [];
    }
    surfaces.oracle.maps(state.oracle, state.objects, state.object?.id);
    refresh();
    draw();
  }

  /** The oracle map of `id` from the worker, once (state.oracle.maps). */
  async function fetchTruth(id) {
    if (!hasMap(state, id) || state.oracle.maps[id]) return;
    try {
      state.oracle.maps[id] = await pool.session(OP.truth, { object: id });
    } catch (e) {
      state.oracle.maps[id] = { error: e.message };
    }
  }

  /** A new object was chosen in the learning view: the race offers it, and a revealed truth follows it. */
  async function objectChosen(o) {
    if (hasMap(state, o.id)) $('race-object').value = o.id;
    if (state.oracle.revealed) await fetchTruth(o.id);
    draw();
  }

  async function toggle() {
    state.oracle.revealed = !state.oracle.revealed;
    refresh();
    draw();
    if (state.oracle.revealed && state.object) await fetchTruth(state.object.id);
    draw();
  }

  /** The learning view's truth panel. */
  const draw = () => surfaces.learn?.truth(state.session, state.oracle, state.object, state.objects);

  /** The oracle bandit config of the race and the comparison: the core's default with the page's seed. */
  const oracleConfig = (extra) => ({ ...state.core.oracle, seed: Number($('oracle-seed').value), ...extra });

  /** Opens a race with the controls' object, algorithms and run (the worker scans every map's object once). */
  async function startRace() {
    const args = { config: oracleConfig({ algorithms: [$('race-a').value, $('race-b').value] }), object: $('race-object').value, run: Number($('race-run').value) };
    state.race = null;
    state.raceStatus = { opening: true, note: 'Scanning the objects with maps…' };
    refresh();
    try {
      drawOracle();
      await fetchTruth(args.object);
      const truth = state.oracle.maps[args.object];
      if (truth.error) throw new Error(truth.error);
      state.race = raceState(args, await raceWorker(OP.raceOpen, args));
      state.raceStatus.note = text.raceNote(state.race, state.objects);
      demo.races = (demo.races ?? 0) + 1;
    } catch (e) {
      state.raceStatus.note = `Could not start the race: ${e.message}`;
    }
    state.raceStatus.opening = false;
    refresh();
    drawOracle();
  }

  /** One pull of each lane that has not decided. */
  async function stepRace(race) {
    recordRaceStep(race, await raceWorker(OP.raceStep));
    drawOracleSoon();
  }

  async function raceTask(name, fn) {
    const race = state.race;
    race.task = name;
    refresh();
    try {
      await fn(race);
    } catch (e) {
      state.raceStatus.note = `Race failed: ${e.message}`;
    }
    race.task = null;
    refresh();
    drawOracleSoon();
  }

  /** Pulls until both lanes have decided (or Stop), at the pace the control sets. */
  const runRace = () => raceTask('run', async (race) => {
    while (race.task === 'run' && state.race === race && !raceOver(race)) {
      await stepRace(race);
      const pause = Number($('race-pace').value);
      if (pause > 0) await new Promise((r) => setTimeout(r, pause));
    }
  });

  async function runCompare() {
    const config = oracleConfig({ runs: Number($('cmp-runs').value) });
    const cmp = state.compare;
    Object.assign(cmp, { running: true, progress: 0, note: 'Running…' });
    refresh();
    const t0 = performance.now();
    try {
      drawOracle();
      cmp.report = await pool.run(OP.compare, { config }, ({ fraction, partial, partialRuns }) => {
        cmp.progress = fraction;
        if (partial) {
          cmp.report = partial;
          cmp.note = `First ${partialRuns} runs per object drawn; running…`;
          drawOracle();
        } else drawOracleStatus();
      });
      cmp.progress = 1;
      cmp.note = `${config.runs} runs per object in ${((performance.now() - t0) / 1000).toFixed(1)} s.`;
      demo.compared = (demo.compared ?? 0) + 1;
    } catch (e) {
      cmp.note = `Comparison failed: ${e.message}`;
    }
    cmp.running = false;
    refresh();
    drawOracle();
  }

  /** The oracle view's status lines (drawn even while the view is hidden: they are text only). */
  const drawOracleStatus = () => surfaces.oracle?.status(state);

  /** The oracle view: its status lines, and the race and the comparison if the view is shown (hidden canvases have no size). */
  function drawOracle() {
    drawOracleStatus();
    if ($('view-oracle').hidden || !surfaces.oracle) return;
    if (state.race) surfaces.oracle.race(state.race, state.oracle.maps[state.race.object]);
    surfaces.oracle.compare(state.compare.report, state.objects);
  }

  const drawOracleSoon = onNextFrame(drawOracle);

  function wire() {
    const b = app.buttons;
    b.reveal.addEventListener('click', toggle);
    b.raceStart.addEventListener('click', startRace);
    b.raceStep.addEventListener('click', () => raceTask('step', stepRace));
    // While the race runs this button stops it (between two pulls).
    b.raceRun.addEventListener('click', () => { if (state.race.task === 'run') state.race.task = 'stop'; else runRace(); });
    b.compare.addEventListener('click', runCompare);
    onPointer($('cv-truth'), (x, y) => {
      surfaces.learn?.truthHover(state.session, state.object && state.oracle.maps[state.object.id], x, y);
    });
    onPointer($('cv-race-truth'), (x, y) => {
      const truth = state.race?.object && state.oracle.maps[state.race.object];
      if (truth && !truth.error) surfaces.oracle.hover(truth, x, y);
    });
  }

  return { wire, loadMapIndex, objectChosen, draw, drawOracle };
}
