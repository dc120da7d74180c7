// The only module that imports the wasm package (crate/wasm/, generated pkg/grasp_bandit.d.ts). It turns
// the wasm API into the few plain-data operations the page needs and runs inside the Web Worker
// (worker.js), so everything it returns must be structured-cloneable: plain objects, arrays, typed arrays.
// wasm class instances (Scan, LearningSession) stay here and are freed here.
//
// No pipeline logic lives here: every decision (next arm, accept/reject, pick outcome, study numbers)
// comes from the wasm core. This module calls the exports and converts layouts. The package is built from
// the same commit as the page, so every export named here exists.

/**
 * Where the wasm package is served: `pkg/` beside `src/` (web/serve.mjs maps it to the repository's pkg/;
 * `make site` copies it there), so the page works from any folder of any static host.
 */
const PKG_URL = new URL('../pkg/grasp_bandit.js', import.meta.url).href;

let wasm = null;

/**
 * Loads and instantiates the wasm module. Returns its version, the grid (see `grid()`), the Table 1
 * protocol's constants (`protocolInfo()`: {check_picks}) and the oracle bandit's default config
 * (`defaultOracleBanditConfig()`).
 */
export async function load() {
  try {
    wasm = await import(PKG_URL);
  } catch (e) {
    throw new Error(`The WebAssembly package could not be loaded from ${PKG_URL} (${e.message}). ` +
      'Run `make demo` in the repository: it builds the package (pkg/) and serves the page.');
  }
  try {
    await wasm.default();
  } catch (e) {
    throw new Error(`The WebAssembly module failed to start (${e.message}). Rebuild it with \`make demo\` and reload.`);
  }
  return { version: wasm.version(), grid: grid(), protocol: wasm.protocolInfo(), oracle: wasm.defaultOracleBanditConfig() };
}

/**
 * The arm grid as the core defines it, for the page's grid.js: `gridInfo()` ({grid_cells, orientations,
 * arm_count, cell_size_m}) and, from `armToGrasp` of every arm, each arm's cell and orientation (Uint8Arrays
 * by arm id: ix, iy, orientation) and each orientation's closing direction (closing_rad by orientation). The
 * page never computes an arm id itself, so the core's arm layout is written down in one place only.
 */
function grid() {
  const info = wasm.gridInfo();
  const ix = new Uint8Array(info.arm_count), iy = new Uint8Array(info.arm_count);
  const orientation = new Uint8Array(info.arm_count), closing_rad = new Float32Array(info.orientations);
  for (let arm = 0; arm < info.arm_count; arm++) {
    const g = wasm.armToGrasp(arm);
    ix[arm] = g.ix;
    iy[arm] = g.iy;
    orientation[arm] = g.orientation;
    closing_rad[g.orientation] = g.closing_rad;
  }
  return { ...info, ix, iy, orientation, closing_rad };
}

// ---------------------------------------------------------------- catalog

/**
 * The 30 objects as `objects()` lists them ({id, name, mass_kg, parts (a count), transparent_parts, material,
 * size_m, description}), with the part geometry from `objectSpec(id)` under `shapes` (the catalog's Part
 * records: {shape: {kind, ...}, translation_m, rotation_rad as a scaled axis, transparent, ...}, z up).
 */
export function catalog() {
  return wasm.objects().map((o) => ({
    ...o,
    shapes: wasm.objectSpec(o.id).parts,
  }));
}

// ---------------------------------------------------------------- perception

/**
 * The perception stages of a session's scan (flat row-major Float32Arrays):
 * - readingCount, and readings [x, y, z, ...] metres (the raster's IR readings);
 * - depthMap: the 1 mm Parzen map, depthMapCells per side, [iy][ix], metres above the table, NaN where
 *   no reading reached (Parzen weight 0);
 * - model: the grid's heights (grid_cells per side), [iy][ix], metres;
 * - prior: the prior of every arm, by arm id;
 * - bestArm: the arm the prior likes best (column Prior of Table 1).
 */
function perceptionOf(s) {
  const depthMap = s.depthMap();
  // Cells no reading reached have Parzen weight 0 (the core stores height 0 there): drawn as unobserved.
  const w = s.depthWeights();
  for (let i = 0; i < depthMap.length; i++) if (!(w[i] > 0)) depthMap[i] = NaN;
  return {
    readingCount: s.readings,
    readings: s.readingPoints(),
    depthMap,
    depthMapCells: s.depthMapCells,
    model: s.model(),
    prior: s.prior(),
    bestArm: s.bestArm(),
  };
}

// ---------------------------------------------------------------- learning session

const POLICY_CODES = { continue: 0, accept: 1, reject: 2 };

/**
 * One learning session: the core's `LearningSession` (the same session type `grasp-bandit table1` and the
 * npm package run), which scans the object, builds the prior, starts the bandit and, on every `step`,
 * lets the bandit name an arm, simulates that pick with rapier (its seed derived by the core from the
 * session seed and the pick index) and observes the outcome. Nothing is decided or derived here.
 */
export class Learning {
  /** `config`: the core's SessionConfig ({object, algorithm, params, seed}), as `evaluateObject` takes it. */
  constructor(config) {
    this.session = new wasm.LearningSession(config);
    this.done = this.session.decision() ?? null;
  }

  /** The scan the session learns from (see perceptionOf). */
  perception() {
    const s = this.session.scan();
    try {
      return perceptionOf(s);
    } finally {
      s.free();
    }
  }

  /**
   * Makes one pick (`recordPoses`: keep the bodies' poses for the animation). Returns
   * {pull, arm, grasp (the core's armToGrasp), prior, trial, decision}; null once the session has decided.
   */
  step(recordPoses) {
    if (this.done) return null;
    const e = this.session.step(!!recordPoses);
    this.done = this.session.decision() ?? null;
    if (!e) return null;
    return {
      pull: e.index + 1,
      arm: e.arm,
      grasp: wasm.armToGrasp(e.arm),
      prior: e.prior,
      trial: trialForPage(e.record),
      decision: e.decision ?? null,
    };
  }

  /** Per-arm state from the core (see armStates). */
  state() {
    return armStates(this.session);
  }

  /**
   * `picks` check picks at `arm` in Table 1's Prior round, or its Marginal round if `marginal`: {arm,
   * successes, picks}. The core seeds each pick from the session seed, the round, the arm and the pick number
   * only, so the count does not depend on training, on which worker asks, or on what else that worker checked.
   */
  checkArm(arm, picks, marginal = false) {
    const [successes, n] = this.session.checkArm(arm, picks, marginal);
    return { arm, successes, picks: n };
  }

  /** Whether the decided session keeps its first grasp (Table 1's top block: its Prior round is its Marginal). */
  keepsFirstGrasp() {
    return this.session.keepsFirstGrasp() ?? false;
  }

  free() {
    this.session.free();
  }
}

/**
 * Per-arm state of a core session (LearningSession or OracleSession, both by grasp arm id): S, F
 * (Uint32Array), policy (Uint8Array: 0 continue, 1 accept, 2 reject), score (the algorithm's own selection
 * score) and mean (the posterior mean), both Float64Array; pulls and successes so far.
 */
function armStates(session) {
  const decisions = session.decisions();
  const policy = new Uint8Array(decisions.length);
  for (let i = 0; i < decisions.length; i++) policy[i] = POLICY_CODES[decisions[i]] ?? 0;
  const [successes, pulls] = session.training();
  return {
    S: session.successes(),
    F: session.failures(),
    policy,
    score: session.scores(),
    mean: session.posteriorMeans(),
    pulls,
    successes,
  };
}

/**
 * A trial record for the page: {success, stage, reason, executed, frames}, frames being
 * [{t_s, palm: [x,y,z], palmQuat: [x,y,z,w], fingers: [[x,y,z],[x,y,z]], object, objectQuat}].
 */
function trialForPage(t) {
  const frames = (t.poses || []).map((p) => ({
    t_s: p.time_s,
    palm: p.palm.position_m,
    palmQuat: p.palm.quaternion,
    fingers: p.fingers.map((f) => f.position_m),
    object: p.object.position_m,
    objectQuat: p.object.quaternion,
  }));
  return {
    success: t.success,
    stage: t.stage,
    reason: t.reason ?? null,
    executed: { x_m: t.executed_x_m, y_m: t.executed_y_m, closing_rad: t.executed_closing_rad },
    grip_gap_m: t.grip_gap_m,
    needs_reset: t.needs_reset,
    frames,
  };
}

// ---------------------------------------------------------------- policy, study

/** The policy table for `params` up to `maxCount` successes / failures: {table, rules} from the core. */
export function policyTable(params, maxCount) {
  const { k, accept, reject, epsilon } = params;
  return wasm.policyTable({ k, accept, reject, epsilon, max_count: maxCount });
}

/**
 * The simulation study (paper Section 4.1) with the core's default parameters, `runs` runs from `seed`
 * on instance family `family`. `onProgress(done, total)` is the core's per-run callback. The result is
 * the CLI's `study --json` document.
 */
export function study({ runs, seed, family }, onProgress) {
  const config = { ...wasm.defaultStudyConfig(), runs: Number(runs), seed: Number(seed), family };
  return wasm.runStudy(config, onProgress);
}

// ---------------------------------------------------------------- oracle bandit

/**
 * An oracle map file (data/oracle/*.json, parsed) checked by the core and laid out by grasp arm id:
 * {object, rates (Float64Array), covered (Uint8Array, 1 where the map measured the arm), arms, best_arm,
 * best_rate}.
 */
export function truthMap(file) {
  const m = wasm.oracleMap(file);
  return { ...m, rates: Float64Array.from(m.rates), covered: Uint8Array.from(m.covered, Number) };
}

/**
 * The oracle bandit's benchmark (`oracleBandit`): every algorithm of `request.config` through the Table 1
 * protocol on the maps of `request.maps`. `onProgress(done, total)` after each algorithm on each object.
 */
export function oracleBandit(request, onProgress) {
  return wasm.oracleBandit(request, onProgress);
}

/**
 * The objects of an oracle bandit request, scanned once (the core's `OracleBench`), from which `lane()`
 * opens runs to step.
 */
export class OracleBench {
  constructor(request) {
    this.bench = new wasm.OracleBench(request);
  }

  /** Run `run` of `algorithm` on `object`, stepped by the returned OracleLane. */
  lane(object, algorithm, run) {
    return new OracleLane(this.bench.session(object, algorithm, run));
  }

  free() {
    this.bench.free();
  }
}

/** One run of the oracle bandit (the core's `OracleSession`), a training pull per `step()`. */
export class OracleLane {
  constructor(session) {
    this.session = session;
    this.algorithm = session.algorithm;
    /** The Prior column's arm. */
    this.priorArm = session.priorArm;
    this.done = this.session.decision() ?? null;
  }

  /** The prior the algorithm searches from (the bench's scan), by grasp arm. */
  prior() {
    return this.session.prior();
  }

  /** One pull: {pull (from 1), arm, success, decision}; null once the algorithm has decided. */
  step() {
    if (this.done) return null;
    const e = this.session.step();
    this.done = this.session.decision() ?? null;
    if (!e) return null;
    return { pull: e.index + 1, arm: e.arm, success: e.success, decision: e.decision ?? null };
  }

  /** Per-arm state from the core (see armStates). */
  state() {
    return armStates(this.session);
  }

  /**
   * The Table 1 protocol of this run, once decided: {prior_arm, decision, block, prior, training, marginal,
   * learned_rate} (counts as [successes, picks]).
   */
  result() {
    return this.session.finish();
  }

  free() {
    this.session.free();
  }
}
