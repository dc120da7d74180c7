// The race's runs in the worker: the core's OracleBench and OracleSession wrapped for the page's plain-data
// protocol (engine.js loads the package).

import { api } from './engine.js';
import { armStates } from './learning.js';

/**
 * The objects of an oracle bandit request, scanned once (the core's `OracleBench`), from which `lane()`
 * opens runs to step.
 */
export class OracleBench {
  constructor(request) {
    this.bench = new (api().OracleBench)(request);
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
