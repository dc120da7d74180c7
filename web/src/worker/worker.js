// A Web Worker that runs the wasm core, so picks (rapier physics) and the study never block the page. The
// page starts a small pool of them (pool/pool.js); all run this same file.
// The operations and messages are pool/protocol.js's. A worker holds learning sessions by a key the page chooses
// (the page's own session is LIVE_SESSION), so one worker can serve the page's session and several others.

import * as engine from './engine.js';
import { Learning } from './learning.js';
import { oracleOps } from './oracleops.js';
import { OP } from '../pool/protocol.js';

/** Open learning sessions by key: {learning: Learning, config (as JSON), stop: boolean}. */
const sessions = new Map();

function session(key) {
  const s = sessions.get(key);
  if (!s) throw new Error(`no learning session ${key}: choose an object first`);
  return s;
}

function close(key) {
  sessions.get(key)?.learning.free();
  sessions.delete(key);
}

/** The key under which checkArm keeps the session it opened for a config no open session has. */
const CHECK_KEY = 'check';

const ops = {
  ...oracleOps,
  [OP.load]: () => engine.load(),
  [OP.catalog]: () => engine.catalog(),
  [OP.policyTable]: ({ params, maxCount }) => engine.policyTable(params, maxCount),

  /**
   * Starts learning session `key` on `config` (the core's SessionConfig: scan, prior, bandit), replacing
   * any session of that key. Returns the scan and the first per-arm state.
   */
  [OP.open]: ({ key, config }) => {
    close(key);
    const learning = new Learning(config);
    sessions.set(key, { learning, config: JSON.stringify(config), stop: false });
    const scan = learning.perception();
    return { scan, state: learning.state(), confidence: learning.confidence(scan.bestArm) };
  },

  [OP.close]: ({ key }) => close(key),

  /** One pick of session `key`: {pull, arm, grasp, trial (with frames for the animation), decision, state}. */
  [OP.pick]: ({ key, recordPoses = true }) => onePick(session(key), recordPoses),

  /** What decides arm `arm` of session `key` now (the core's ArmConfidence). */
  [OP.armConfidence]: ({ key, arm }) => session(key).learning.confidence(arm),

  /**
   * Picks until the bandit decides (or `stop`), one core `step` at a time, posting every pick as progress
   * (with poses when the page animates). Stepping here rather than calling the core's runToDecision keeps
   * Stop responsive and lets the page draw each pick as it happens.
   */
  [OP.runToDecision]: async ({ key, recordPoses = false }, progress) => {
    const s = session(key);
    s.stop = false;
    while (!s.learning.done && !s.stop) {
      progress(onePick(s, recordPoses));
      // Let the `stop` message in between picks.
      await new Promise((r) => setTimeout(r, 0));
    }
    return { decision: s.learning.done, stopped: s.stop };
  },

  [OP.stop]: ({ key }) => {
    const s = sessions.get(key);
    if (s) s.stop = true;
    return true;
  },

  /**
   * `picks` check picks at `arm` for `config` (the core's checkArm): {arm, successes, picks}. Any open
   * session with that config serves (the count depends on the config, the arm and the pick numbers only);
   * otherwise the worker opens one under CHECK_KEY, so a second arm of the same check costs no new scan.
   */
  [OP.checkArm]: ({ config, arm, picks, marginal = false }) => sessionFor(config).learning.checkArm(arm, picks, marginal),

  /**
   * The what-if batch: `picks` picks at `arm` for `config` in the check's Prior round (so both sides of a
   * what-if pick with the same seeds), with the core's 95 % interval of the rate.
   */
  [OP.rateBatch]: ({ config, arm, picks }) => {
    const c = sessionFor(config).learning.checkArm(arm, picks, false);
    return { ...c, interval: engine.rateInterval(c.successes, c.picks) };
  },

  /** One object's Table 1 row for `config` (the core's protocol, as `grasp-bandit table1` runs it). */
  [OP.evaluate]: ({ config }) => engine.evaluateObject(config),

  /** The Table 1 of `rows` (finished rows of `config`) with the CLI's summaries, from the core. */
  [OP.table1Report]: ({ rows, config }) => engine.table1Report(rows, config),

  [OP.rateIntervals]: ({ counts }) => counts.map(([successes, picks]) => engine.rateInterval(successes, picks)),

  /** Whether decided session `key` keeps its first grasp (the core's rule for Table 1's top block). */
  [OP.keepsFirstGrasp]: ({ key }) => session(key).learning.keepsFirstGrasp(),

  /**
   * The study, drawn as it goes: run i of a study depends only on (seed, i), so the study of the first
   * n runs is exactly a prefix of the full one. The worker runs it for a tenth, a third, then all of the
   * runs, posting each complete core report, so Figure 4 appears early and sharpens (1.43 x the work).
   */
  [OP.study]: (args, progress) => {
    const runs = Number(args.runs);
    const stages = [...new Set([Math.ceil(runs / 10), Math.ceil(runs / 3), runs])].filter((n) => n >= 10 || n === runs);
    const total = stages.reduce((a, b) => a + b, 0);
    let before = 0;
    let report = null;
    for (const n of stages) {
      report = engine.study({ ...args, runs: n }, (done) => {
        if (done % 10 === 0 || done === n) progress({ done: before + done, total });
      });
      before += n;
      if (n !== runs) progress({ done: before, total, partial: report, partialRuns: n });
    }
    return report;
  },
};

/**
 * A session with config `config` for check picks: any open session with that config serves (a check count
 * depends on the config, the arm and the pick numbers only); otherwise the worker opens one under CHECK_KEY,
 * so a second arm of the same config costs no new scan.
 */
function sessionFor(config) {
  const json = JSON.stringify(config);
  let s = [...sessions.values()].find((x) => x.config === json);
  if (!s) {
    close(CHECK_KEY);
    s = { learning: new Learning(config), config: json, stop: false };
    sessions.set(CHECK_KEY, s);
  }
  return s;
}

/** One pick of session `s`, with the per-arm state after it and what now decides the picked arm. */
function onePick(s, recordPoses) {
  const r = s.learning.step(recordPoses);
  const confidence = r ? s.learning.confidence(r.arm) : null;
  return { ...(r ?? { decision: s.learning.done }), state: s.learning.state(), confidence };
}

self.onmessage = async (ev) => {
  const { id, op, args } = ev.data;
  const progress = (p) => self.postMessage({ id, progress: p });
  try {
    if (!Object.hasOwn(ops, op)) throw new Error(`unknown operation ${op}`);
    const result = await ops[op](args ?? {}, progress);
    self.postMessage({ id, result });
  } catch (e) {
    self.postMessage({ id, error: e && e.message ? e.message : String(e) });
  }
};
