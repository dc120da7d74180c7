// The page's state, in one object: what the core has given (version, grid, catalog), the learning session
// shown, what is running, and the study. Everything on the page is drawn from it, and every control's
// enabled state and label is derived from it by `controls()`. Only main.js's actions change it; the views
// (views.js, maps.js, chart.js, study.js, scene3d.js) read what they are given.
//
// A new panel adds its own field here (e.g. a race of several sessions: `race: [learningState, ...]`), its
// builders to views.js, and its controls to `controls()`.

/** The state of a page that has not loaded the core yet. */
export function createState() {
  return {
    /** The core once loaded: {version, grid: Grid}. */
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
    /** The study view: the core's last study document, and whether a study is running. */
    study: { doc: { results: [] }, running: false },
  };
}

/**
 * A new learning session: `config` (the core's SessionConfig, as `evaluateObject` takes it) and the worker's
 * answer to `open` ({scan, state}).
 */
export function learningState(config, { scan, state }) {
  return {
    config,
    /** The perception stages (engine.js perceptionOf): readings, depth map, model, prior, bestArm. */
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
  const { session, task } = state;
  const learning = !!session && !session.decision;
  const running = task === 'run';
  return {
    pick: { disabled: !learning || task !== null },
    // While a run goes on this button stops it.
    run: { disabled: !learning || (task !== null && !running), label: running ? 'Stop' : 'Run to decision' },
    reset: { disabled: !state.object || task !== null },
    check: { disabled: session?.decision?.arm == null || task !== null },
    study: { disabled: !state.core || state.study.running },
  };
}
