// A learning session in the worker: the core's LearningSession wrapped for the page's plain-data protocol
// (engine.js loads the package). Nothing is decided or derived here: the core scans, chooses, simulates
// and judges; this module converts layouts.

import { api } from './engine.js';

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
    this.session = new (api().LearningSession)(config);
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
      grasp: api().armToGrasp(e.arm),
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

  /**
   * What decides `arm` now, from the session's bandit (the core's ArmConfidence): {arm, successes, failures,
   * alpha, beta, mean, prior, k, epsilon, p_above, p_below, p_band, accept_level, reject_level, rule,
   * verdict, score, sampled_rate, density (101 points on [0, 1])}.
   */
  confidence(arm) {
    return this.session.armConfidence(arm);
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
export function armStates(session) {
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
