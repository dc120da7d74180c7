// The worker's operations on the oracle maps (protocol.js): the list of maps and each map as the core
// reads it, the race (one OracleBench of every map and a lane per algorithm, kept in this worker) and the
// comparison, drawn as it goes. worker.js dispatches to them.

import * as engine from './engine.js';
import { OracleBench } from './oraclelane.js';
import * as oracle from './oraclemaps.js';
import { OP } from '../pool/protocol.js';

/**
 * The race: its bench (all the maps, scanned once, kept while the config stays the same: {key, bench}) and
 * its lanes (oraclelane.js OracleLane), one per algorithm.
 */
const race = { bench: null, lanes: [] };

function closeRace() {
  for (const lane of race.lanes) lane.free();
  race.lanes = [];
}

/** The bench of every map for oracle bandit `config`, reused while neither the maps nor the config change. */
async function raceBench(config) {
  const maps = await oracle.loadAllMaps();
  const key = JSON.stringify({ objects: maps.map((m) => m.object), config });
  if (race.bench?.key !== key) {
    closeRace();
    race.bench?.bench.free();
    race.bench = null;
    race.bench = { key, bench: new OracleBench({ maps, config }) };
  }
  return race.bench.bench;
}

/** One lane's answer: its last pull (if any), its per-arm state and, once it has decided, its protocol result. */
function laneAnswer(lane, pull) {
  return { pull, state: lane.state(), decision: lane.done, result: lane.done ? lane.result() : null };
}

/**
 * The race's answer: every lane's, and once all have decided the winner by the core's rule (a lane index,
 * or null for a draw; undefined while the race goes on).
 */
function raceAnswer(lanes) {
  const over = lanes.every((l) => l.result);
  return { lanes, winner: over ? engine.raceWinner(lanes.map((l) => l.result)) : undefined };
}

export const oracleOps = {
  /** The oracle maps there are: [{object, file}]. */
  [OP.oracleIndex]: () => oracle.mapIndex(),

  /**
   * The oracle map of `object` as the core reads it (engine.truthMap), with what the file says of where it
   * came from: trials_per_arm, seed and produced_by where the file has them (null otherwise).
   */
  [OP.truth]: async ({ object }) => {
    const file = await oracle.loadMap(object);
    return { ...engine.truthMap(file), trials_per_arm: file.trials_per_arm ?? null, seed: file.seed ?? null, produced_by: file.produced_by ?? null };
  },

  /**
   * Starts a race on `object`: run `run` of each of `config.algorithms` on the oracle bandit of every map
   * with oracle bandit `config` (the held-out kernels need the other maps), replacing any race. Returns the prior
   * the lanes search from, the Prior column's arm and every lane's first state.
   */
  [OP.raceOpen]: async ({ config, object, run }) => {
    const bench = await raceBench(config);
    closeRace();
    race.lanes = config.algorithms.map((a) => bench.lane(object, a, run));
    const [first] = race.lanes;
    return { prior: first.prior(), priorArm: first.priorArm, ...raceAnswer(race.lanes.map((l) => laneAnswer(l, null))) };
  },

  /** One pull of every lane that has not decided (lanes that have keep their last answer, with pull null). */
  [OP.raceStep]: () => {
    if (!race.lanes.length) throw new Error('no race: start one first');
    return raceAnswer(race.lanes.map((l) => (l.done ? laneAnswer(l, null) : laneAnswer(l, l.step()))));
  },

  /**
   * The oracle bandit's benchmark on every map with `config`, drawn as it goes like the study: run r depends
   * only on (seed, r), so the report of the first n runs is exactly that of a run with `runs = n`. The
   * worker runs a tenth of the runs first (at least 2), posting that report, then all of them.
   */
  [OP.compare]: async ({ config }, progress) => {
    const maps = await oracle.loadAllMaps();
    const runs = Number(config.runs);
    const stages = [...new Set([Math.max(2, Math.ceil(runs / 10)), runs])].filter((n) => n <= runs);
    const work = stages.reduce((a, b) => a + b, 0);
    let before = 0;
    let report = null;
    for (const n of stages) {
      report = engine.oracleBandit({ maps, config: { ...config, runs: n } }, (done, total) => {
        progress({ fraction: (before + (n * done) / total) / work });
      });
      before += n;
      if (n !== runs) progress({ fraction: before / work, partial: report, partialRuns: n });
    }
    return report;
  },
};
