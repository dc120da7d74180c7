// The page's state, in one object: what the core has given (version, grid, catalog), the learning session
// shown, what is running, the oracle maps (the truth), the race, the comparison, the study, Table 1 and the
// "what if" settings. Everything on
// the page is drawn from it, and every control's enabled state and label is derived from it by
// `controls()`. Only the controllers (each view's control.js: learn/, truth/, study/, tour/, table1/, whatif/) change it;
// the views (each folder's view.js, learn/confidence.js, scene3d/view.js, and the builders of ui/ and
// learn/cards.js) read what they are given.
//
// A new panel adds its own field here, its view module, and its controls to `controls()`.

/** The state of a page that has not loaded the core yet. */
export function createState() {
  return {
    /**
     * The core once loaded: {version, grid: Grid, protocol: {check_picks}, oracle (the oracle bandit's
     * default config), defaults (configDefaults()), algorithms, families, gripper, settings (trialSettingsTable()), overrides
     * (objectOverrideTable())} (worker/engine.js `load`).
     */
    core: null,
    /** Why the page cannot start (a sentence with the command that fixes it), once it knows. */
    loadError: null,
    /** The catalog: engine.catalog() entries. */
    objects: [],
    /** The catalog entry chosen. */
    object: null,
    /** The learning session shown (learningState), null before the first scan or after a failed one. */
    session: null,
    /** What the page's session is doing: null (idle), 'scan', 'pick', 'run' or 'check'. */
    task: null,
    /**
     * The study view: the core's last study document (or the partial one while it runs), whether a study is
     * running, its progress (0..1) and the line under the button.
     */
    study: { doc: { results: [] }, running: false, progress: 0, note: '' },
    /**
     * The oracle maps: `index` the objects that have one ([{object, file}]; null until the list has come),
     * `error` why there is no list; `maps` the maps fetched so far by object id (the worker's `truth`
     * answers: {rates, covered, best_arm, ...} or {error}); `revealed` whether the learning view shows the
     * truth map.
     */
    oracle: { index: null, error: null, maps: {}, revealed: false },
    /** The race (raceState), null before the first and while one opens. */
    race: null,
    /**
     * The race panel's line (`note`: what the race is, or why it could not start or failed) and whether a race
     * is being opened (the worker scans every map's object first).
     */
    raceStatus: { opening: false, note: '' },
    /**
     * The comparison: the core's last oracle bandit report (or the partial one while it runs), whether one is
     * running, its progress (0..1) and the line under the button.
     */
    compare: { report: null, running: false, progress: 0, note: '' },
    /**
     * The tour: the step shown (a tour/steps.js step, null outside the tour) and whether its scripted run is
     * playing, with the line under its buttons.
     */
    tour: { step: null, playing: false, note: '' },
    /** The Table 1 view's run (table1State), null before the first. */
    table1: null,
    /**
     * The "what if" panel: `values` the changed settings by their row name in the core's tables
     * (`grip_force_n`, `pad_friction_range[1]`, `mass_factor`; a setting at the paper's value is not kept),
     * which the learning session, its check and Table 1 run with; `arm` the arm under study kept across a
     * restart; `batch` the last batch at it (whatif/view.js `batch`).
     */
    whatIf: { values: {}, arm: null, batch: null },
  };
}

/**
 * A Table 1 run: `config` (the session config every object's row is run with; `config.object` is each
 * object's own) over the catalog ids `objects`, in the paper's order. `rows` the finished rows by id
 * (evaluateObject's), `report` the core's table1Report of them (after every row), `intervals` the core's 95 %
 * intervals of its totals' pooled counts (Prior, Training, Marginal, then the paper's three), `running`, `stopping`
 * (Stop was pressed: the objects under way finish), the start time and the wall time of each finished row.
 */
export function table1State(config, objects) {
  return { config, objects, rows: {}, report: null, intervals: null, running: true, stopping: false, workers: 0, started_ms: 0, elapsed_ms: 0, error: null };
}

/** Finished and asked-for objects of Table 1 run `t`. */
export const table1Progress = (t) => ({ done: Object.keys(t.rows).length, total: t.objects.length });

/** Whether the list of oracle maps `index` ([{object, file}], or null while it has not come) has one of `id`. */
export const listed = (index, id) => !!index?.some((m) => m.object === id);

/** Whether catalog object `id` has an oracle map (false while the list of maps has not come). */
export const hasMap = (state, id) => listed(state.oracle.index, id);

/** The catalog objects that have an oracle map, in catalog order. */
export const objectsWithMaps = (index, objects) => objects.filter((o) => listed(index, o.id));

/**
 * A race: `config` (the oracle bandit config both lanes run with), `object` (catalog id), `run`, and the
 * worker's answer to `raceOpen` ({prior, priorArm, lanes}). `task`: null, 'step', 'run', or 'stop' (a run
 * asked to stop after its current pull).
 */
export function raceState({ config, object, run }, { prior, priorArm, lanes, winner }) {
  return {
    config,
    object,
    run,
    /** The prior both lanes search from (the bench's scan), by grasp arm, and its best arm (Prior column). */
    prior,
    priorArm,
    lanes: lanes.map((answer, i) => ({
      algorithm: config.algorithms[i],
      /** The core's per-arm state after the last pull (as a learning session's). */
      arms: answer.state,
      /** Every pull, in order: {pull (from 1), arm, success}. */
      log: [],
      /** [picks, successes] after each pull, from none. */
      curve: [[0, 0]],
      latest: null,
      decision: answer.decision,
      /** The Table 1 protocol of the run, once decided (OracleLane.result()). */
      result: answer.result,
    })),
    task: null,
    /** The winning lane's index once every lane has decided (the core's rule), null for a draw. */
    winner,
  };
}

/** Takes in the worker's answer to `raceStep`: one answer per lane, and the winner once the race is over. */
export function recordRaceStep(race, { lanes: answers, winner }) {
  race.winner = winner;
  answers.forEach((a, i) => {
    const lane = race.lanes[i];
    lane.arms = a.state;
    if (a.pull) {
      lane.latest = a.pull.arm;
      lane.log.push({ pull: a.pull.pull, arm: a.pull.arm, success: a.pull.success });
      lane.curve.push([a.state.pulls, a.state.successes]);
    }
    lane.decision = a.decision;
    lane.result = a.result;
  });
}

/** Whether every lane of the race has decided. */
export const raceOver = (race) => race.lanes.every((l) => l.decision);

/** The race's winning lane by the core's rule (`raceWinner`, asked by the worker); null for a draw or while the race goes on. */
export const raceWinner = (race) => (raceOver(race) && race.winner != null ? race.lanes[race.winner] : null);

/**
 * A new learning session: `config` (the core's SessionConfig, as `evaluateObject` takes it) and the worker's
 * answer to `open` ({scan, state}).
 */
export function learningState(config, { scan, state, confidence }) {
  return {
    config,
    /** The perception stages (worker/learning.js perceptionOf): readings, depth map, model, prior, bestArm. */
    scan,
    /** The core's per-arm state after the last pick: {S, F, policy, score, mean, pulls, successes}. */
    arms: state,
    /** Every pick's record, in order. */
    log: [],
    /** The core's training count after each pick, from none: [picks, successes, failures]. */
    curve: [[0, 0, 0]],
    /** Arm of the last pick. */
    latest: null,
    /** How the search ended ({kind, arm}), once it has. */
    decision: null,
    /** The Prior vs Marginal check: null, {running: true}, {prior, marginal, workers, ms} or {error}. */
    check: null,
    /** The core's ArmConfidence of the last pick's arm (before any pick: of the prior's favourite). */
    confidence,
    /** The ArmConfidence of an arm the reader chose on the map (the posterior panel shows it), or null. */
    shown: null,
  };
}

/** Takes in the worker's answer to a pick: the per-arm state, and the pick and decision if there are. */
export function recordPick(session, r) {
  session.arms = r.state;
  if (r.arm != null && r.trial) {
    session.latest = r.arm;
    session.log.push(r);
    const { pulls, successes } = r.state;
    session.curve.push([pulls, successes, pulls - successes]);
  }
  if (r.decision) session.decision = r.decision;
  if (r.confidence) session.confidence = r.confidence;
}

/** Training picks and successes so far: the last point of the curve. */
export function training(session) {
  const [picks, successes] = session.curve[session.curve.length - 1];
  return { picks, successes };
}

/** State name of `arm` from the core's per-arm state: its policy code (0 continue, 1 accept, 2 reject) and counts. */
export function armState(arm, { S, F, policy }) {
  if (policy[arm] === 1) return 'accepted';
  if (policy[arm] === 2) return 'rejected';
  return S[arm] + F[arm] > 0 ? 'trying' : 'untried';
}

/** Every control's enabled state (and label, where it changes) for `state`. */
export function controls(state) {
  const { session, task, race } = state;
  const learning = !!session && !session.decision;
  const running = task === 'run';
  const maps = state.oracle.index?.length ?? 0;
  const racing = race?.task === 'run';
  // The race and the comparison share a worker where the pool is small: one at a time.
  const raceBusy = state.raceStatus.opening || (race?.task ?? null) !== null;
  const raceOn = !!race && !raceOver(race) && !state.compare.running;
  return {
    reveal: {
      disabled: !state.object || !hasMap(state, state.object.id),
      label: state.oracle.revealed ? 'Hide the truth' : 'Reveal the truth',
    },
    // The race needs two maps at least: Neighbour PCB's held-out kernel is fitted on the other objects'.
    raceStart: { disabled: !state.core || maps < 2 || raceBusy || state.compare.running },
    raceStep: { disabled: !raceOn || raceBusy },
    // While a race runs this button stops it.
    raceRun: { disabled: !raceOn || (raceBusy && !racing), label: racing ? 'Stop' : 'Run the race' },
    compare: { disabled: !state.core || maps < 2 || state.compare.running || raceBusy },
    pick: { disabled: !learning || task !== null },
    // While a run goes on this button stops it.
    run: { disabled: !learning || (task !== null && !running), label: running ? 'Stop' : 'Run to decision' },
    reset: { disabled: !state.object || task !== null },
    tourPlay: { disabled: !state.tour.step || state.tour.playing || task !== null, label: state.tour.playing ? 'Playing…' : 'Play this step' },
    check: { disabled: session?.decision?.arm == null || task !== null },
    study: { disabled: !state.core || state.study.running },
    whatIfCompare: { disabled: !session || task === 'scan' || !!state.whatIf.batch?.running },
    whatIfReset: { disabled: !Object.keys(state.whatIf.values).length || task !== null },
    table1Run: { disabled: !state.core || !!state.table1?.running, label: state.table1?.running ? 'Running…' : 'Run Table 1' },
    table1Stop: { disabled: !state.table1?.running || state.table1.stopping },
    table1Csv: { disabled: !state.table1?.report || state.table1.running },
    table1Json: { disabled: !state.table1?.report || state.table1.running },
  };
}
