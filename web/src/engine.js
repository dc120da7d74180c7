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
 * Loads and instantiates the wasm module. Returns its version and the grid (see `grid()`).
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
  return { version: wasm.version(), grid: grid() };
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

  /**
   * Per-arm state from the core: S, F (Uint32Array), policy (Uint8Array: 0 continue, 1 accept, 2 reject),
   * score (the algorithm's own selection score) and mean (the posterior mean), both Float64Array.
   */
  state() {
    const decisions = this.session.decisions();
    const policy = new Uint8Array(decisions.length);
    for (let i = 0; i < decisions.length; i++) policy[i] = POLICY_CODES[decisions[i]] ?? 0;
    const [successes, pulls] = this.session.training();
    return {
      S: this.session.successes(),
      F: this.session.failures(),
      policy,
      score: this.session.scores(),
      mean: this.session.posteriorMeans(),
      pulls,
      successes,
    };
  }

  /**
   * `picks` check picks at `arm` (Table 1's Prior and Marginal columns): {arm, successes, picks}. The core
   * seeds each pick from the session seed, the arm and the pick number only, so the count does not depend
   * on training, on which worker asks, or on what else that worker checked.
   */
  checkArm(arm, picks) {
    const [successes, n] = this.session.checkArm(arm, picks);
    return { arm, successes, picks: n };
  }

  free() {
    this.session.free();
  }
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
