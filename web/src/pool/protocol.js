// The worker protocol's operations, named once for both sides: worker/worker.js handles exactly these (and
// refuses any other), and the page calls them by these names (pool.js, the controllers). The message shapes:
// the page posts {id, op, args}; the worker answers {id, result} or {id, error}, and for long operations
// posts {id, progress} first.

export const OP = Object.freeze({
  /** Loads the wasm core: {version, grid, protocol, paper, oracle, defaults, algorithms, families, gripper}. */
  load: 'load',
  /** The catalog with each object's parts. */
  catalog: 'catalog',
  /** The core's policy table for {params, maxCount}. */
  policyTable: 'policyTable',
  /** Opens learning session {key, config}: its scan and first per-arm state. */
  open: 'open',
  /** Closes learning session {key}. */
  close: 'close',
  /** One pick of session {key, recordPoses}. */
  pick: 'pick',
  /** Picks of session {key, recordPoses} until it decides or is stopped, each posted as progress. */
  runToDecision: 'runToDecision',
  /** Asks the run of session {key} to stop after its current pick. */
  stop: 'stop',
  /** What decides arm {key, arm}: the core's ArmConfidence. */
  armConfidence: 'armConfidence',
  /** Check picks {config, arm, picks, marginal} (Table 1's Prior or Marginal round). */
  checkArm: 'checkArm',
  /**
   * The what-if batch {config, arm, picks}: the check's Prior-round picks at `arm` for `config`, with the core's
   * 95 % interval of the rate: {arm, successes, picks, interval: {rate, low, high}}.
   */
  rateBatch: 'rateBatch',
  /** Whether decided session {key} keeps its first grasp (Table 1's top block). */
  keepsFirstGrasp: 'keepsFirstGrasp',
  /** The oracle maps there are. */
  oracleIndex: 'oracleIndex',
  /** The oracle map of {object}, checked by the core. */
  truth: 'truth',
  /** Opens a race {config, object, run}. */
  raceOpen: 'raceOpen',
  /** One pull of every lane of the race that has not decided. */
  raceStep: 'raceStep',
  /** The oracle bandit comparison {config}, drawn as it goes. */
  compare: 'compare',
  /** One object's Table 1 row for session config {config} (the core's evaluateObject). */
  evaluate: 'evaluate',
  /** The Table 1 of finished rows {rows, config}, with the CLI's summaries (the core's table1Report). */
  table1Report: 'table1Report',
  /** The core's 95 % interval of each count of {counts} ([[successes, picks], ...]): [{rate, low, high}, ...]. */
  rateIntervals: 'rateIntervals',
  /** The simulation study {runs, seed, family}, drawn as it goes. */
  study: 'study',
});

/** The key of the page's own learning session in the worker that holds it (worker 0). */
export const LIVE_SESSION = 'live';
