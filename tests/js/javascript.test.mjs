// The API speaks JavaScript (the package as a user gets it): config objects may leave out any field and
// take the documented defaults; bad input throws an Error that names the argument or field, the value and
// what is allowed, in JS terms (never Rust type paths, debug forms or "null pointer passed to rust"); seeds
// may be BigInts; and after every error the module still works.
import test from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { firstDifference, installPackage, pkgDir } from "./helpers.mjs";

const { api } = await installPackage();

/** The defaults the package README lists. */
const PAPER_PARAMS = { k: 0.7, accept: 0.7, reject: 0.95, epsilon: 0.2, max_tries: 50 };
const DEFAULT_STUDY = { runs: 2000, seed: 0, family: "paper20", params: PAPER_PARAMS };
const DEFAULT_POLICY = { k: 0.7, accept: 0.7, reject: 0.95, epsilon: 0.2, max_count: 8 };

/** What no message may contain: the inside of the Rust crate or of the glue. */
const RUST_ISMS = /grasp_bandit::|Some\(|None\b|null pointer|JsValue|Cannot read properties|\b[uif](8|16|32|64|size)\b|struct |`|\d\.\.=?\d|TypeError/;

/** `call()` throws an Error whose message is exactly `message`, and the module works afterwards. */
function throwsExactly(call, message) {
  assert.throws(call, (e) => {
    assert.ok(e instanceof Error, `an Error, got ${e}`);
    assert.equal(e.message, message);
    assert.doesNotMatch(e.message, RUST_ISMS);
    return true;
  });
  assert.equal(api.graspToArm(10, 10, 2), 882, "the module still works");
}

test("the defaults are the paper's, and the package README lists them as configDefaults() returns them", () => {
  assert.deepEqual(api.paperParams(), PAPER_PARAMS);
  assert.deepEqual(api.defaultStudyConfig(), DEFAULT_STUDY);
  const defaults = api.configDefaults();
  assert.deepEqual(defaults.params, PAPER_PARAMS);
  assert.deepEqual(defaults.study, DEFAULT_STUDY);
  assert.deepEqual(defaults.policy, DEFAULT_POLICY);
  assert.deepEqual(defaults.replay, { algorithm: "pcb", params: PAPER_PARAMS, seed: 0 });
  assert.deepEqual([defaults.session.object, defaults.session.algorithm, defaults.session.seed], ["ruler", "pcb", 0]);
  assert.deepEqual(defaults.oracle, api.defaultOracleBanditConfig());
  assert.deepEqual(defaults.oracle.params, PAPER_PARAMS);
  // The README's JSON block after "configDefaults()" (f32 settings written shortest, as serde_json would).
  const readme = readFileSync(join(pkgDir, "README.md"), "utf8");
  const block = readme.split("`configDefaults()` returns all of them")[1]?.match(/```json\n([\s\S]*?)```/)?.[1];
  assert.ok(block, "the README has the defaults block");
  assert.equal(firstDifference(JSON.parse(block), defaults), null, "npm/README.md lists the defaults configDefaults() returns");
});

test("every config object may leave out fields: they take the defaults", () => {
  // runStudy: partial equals the full config written out; no config at all is the default study.
  const partial = api.runStudy({ runs: 500, seed: 1 });
  assert.deepEqual(partial, api.runStudy({ ...DEFAULT_STUDY, runs: 500, seed: 1 }));
  assert.equal(partial.runs, 500);
  assert.deepEqual(api.runStudy({ runs: 40, params: { k: 0.8 } }), api.runStudy({ ...DEFAULT_STUDY, runs: 40, params: { ...PAPER_PARAMS, k: 0.8 } }));
  // A field set to undefined counts as left out (so `{ ...options }` with holes works).
  assert.deepEqual(api.runStudy({ runs: 40, seed: undefined }), api.runStudy({ runs: 40, seed: 0 }));
  // policyTable, replay and BanditSession params.
  assert.deepEqual(api.policyTable({ k: 0.8 }), api.policyTable({ ...DEFAULT_POLICY, k: 0.8 }));
  assert.deepEqual(api.policyTable(), api.policyTable(DEFAULT_POLICY));
  const prior = [0.9, 0.4, 0.2];
  const outcomes = [[0, 0, 1, 0, 0, 0], [1, 1, 1, 1, 1, 1], [0, 0, 0, 0, 0, 0]];
  assert.deepEqual(api.replay({ prior, outcomes }), api.replay({ algorithm: "pcb", params: PAPER_PARAMS, prior, outcomes, seed: 0 }));
  assert.deepEqual(api.replay({ prior, outcomes, params: { max_tries: 3 } }).pulls.length, 3);
  const s = new api.BanditSession("pcb", { max_tries: 2 }, prior);
  s.observe(s.nextArm(), false);
  s.observe(s.nextArm(), false);
  assert.equal(s.decision().kind, "budget");
  s.free();
  assert.equal(new api.BanditSession("pcb", undefined, prior).armCount, 3);
});

test("a learning session and evaluateObject take partial configs, nested settings included", () => {
  const row = api.evaluateObject({ object: "mug", seed: 1, params: { k: 0.8 } });
  assert.deepEqual(row, api.evaluateObject({ object: "mug", algorithm: "pcb", seed: 1, params: { ...PAPER_PARAMS, k: 0.8 } }));
  assert.equal(row.id, "mug");
  // Trial settings: one field changed, the others default; the first pick differs from the default's.
  const pick = (config) => {
    const session = new api.LearningSession(config);
    try {
      return session.step().record;
    } finally {
      session.free();
    }
  };
  const weak = pick({ object: "ruler", seed: 2, trial: { grip_force_n: 0.5 } });
  const normal = pick({ object: "ruler", seed: 2 });
  assert.notDeepEqual(weak, normal, "grip_force_n reached the simulation");
  assert.deepEqual(normal, pick({ object: "ruler", seed: 2, trial: {} }));
  assert.equal(new api.LearningSession().prior().length, 1764, "no config at all: the paper's PCB on the ruler");
});

test("errors in config objects name the field, the value and what is allowed", () => {
  throwsExactly(() => api.runStudy({ runs: "500" }), 'config.runs must be a number, got "500"');
  throwsExactly(() => api.runStudy({ runs: -5 }), "config.runs must be a whole number from 0 to 4294967295, got -5");
  throwsExactly(() => api.runStudy({ runs: 2.5 }), "config.runs must be a whole number from 0 to 4294967295, got 2.5");
  throwsExactly(() => api.runStudy({ rusn: 500 }), 'config has no field "rusn"; its fields are runs, seed, family, params');
  throwsExactly(() => api.runStudy({ family: "paper21" }), 'config.family must be one of "paper20", "uniform50", got "paper21"');
  throwsExactly(() => api.runStudy({ params: 0.7 }), "config.params must be an object, got 0.7");
  throwsExactly(() => api.runStudy("fast"), 'config must be an object, got "fast"');
  throwsExactly(() => api.runStudy({ runs: 1 }, "progress"), 'progress must be a function, got "progress"');
  throwsExactly(() => api.evaluateObject({ object: "mug", params: { k: "0.8" } }), 'config.params.k must be a number, got "0.8"');
  throwsExactly(() => api.evaluateObject({ object: "mug", params: { kk: 0.8 } }), 'config.params has no field "kk"; its fields are k, accept, reject, epsilon, max_tries');
  throwsExactly(() => api.evaluateObject({ object: "mug", algorithm: "greedy" }), 'config.algorithm must be one of "pcb", "ocb", "ocb-tight", "thompson", "uniform", "hdoc", "neighbour-pcb", got "greedy"');
  throwsExactly(() => new api.LearningSession({ trial: { grip_force: 1 } }), 'config.trial has no field "grip_force"; its fields are servo_noise_m, servo_noise_rad, pad, pad_torsion, grip_force_n, timestep_s, solver_iterations, grasp_below_model_m, lift_m, shake_stroke_m, speed_ratio, arm_accel_m_s2, pose_sample_hz, prediction_distance_m, poor_view_servo_gain, placement_noise_m, placement_noise_rad, settle_s, pad_friction_range, run_to_end');
  throwsExactly(() => new api.LearningSession({ trial: { solver_iterations: 0.5 } }), "config.trial.solver_iterations must be a whole number from 0 to 4294967295, got 0.5");
  throwsExactly(() => api.policyTable({ max_count: [] }), "request.max_count must be a number, got an empty array");
  throwsExactly(() => api.replay({ prior: [0.5] }), "request.outcomes must be given (it has no default), got undefined");
  throwsExactly(() => api.replay("outcomes.json"), 'request must be an object with prior and outcomes, got "outcomes.json"');
  throwsExactly(() => api.replay(), "request must be an object with prior and outcomes, got undefined");
  throwsExactly(() => api.replay({ prior: [0.5, "x"], outcomes: [[1], [0]] }), 'request.prior[1] must be a number, got "x"');
  throwsExactly(() => api.replay({ prior: [0.5], outcomes: [[1, 0.5]] }), "request.outcomes[0][1] must be a whole number from 0 to 255, got 0.5");
  throwsExactly(() => api.runStudy(new Map([["runs", 5]])), "config must be an object, got a Map");
  throwsExactly(() => api.runStudy(new Float64Array(2)), "config must be an object, got a Float64Array");
  // An enum given as an object that names no variant (a variant with data is `{ name: data }`).
  throwsExactly(() => new api.LearningSession({ trial: { pad: {} } }), 'config.trial.pad must be one of "rubber", "hard_round", got an object');
  throwsExactly(() => api.runStudy({ runs: 1 }, () => { throw "stop"; }), 'the progress callback threw: "stop"');
});

test("the core's range checks answer at the JS field, with the value as the caller gave it", () => {
  throwsExactly(() => api.runStudy({ runs: 0 }), "config.runs must be at least 1, got 0");
  throwsExactly(() => api.runStudy({ params: { k: 1.5 } }), "config.params.k must be in (0, 1), got 1.5");
  throwsExactly(() => api.evaluateObject({ params: { max_tries: 0 } }), "config.params.max_tries must be >= 1, got 0");
  throwsExactly(() => api.evaluateObject({ params: { epsilon: -1 } }), "config.params.epsilon must be finite and >= 0, got -1");
  throwsExactly(() => new api.LearningSession({ trial: { grip_force_n: -1 } }), "config.trial.grip_force_n must be above 0 and at most 200 N, got -1");
  // An f32 setting: the message shows 0.3 as given, not the f32's 0.30000001192092896.
  throwsExactly(() => new api.LearningSession({ trial: { servo_noise_m: 0.3 } }), "config.trial.servo_noise_m must be 0 to 0.02 m, got 0.3");
  // An element of an array setting is named by its index.
  throwsExactly(() => new api.LearningSession({ trial: { pad_friction_range: [0.8, 0.7] } }), "config.trial.pad_friction_range[1] must be at least pad_friction_range[0] and at most 2, got 0.7");
  throwsExactly(() => new api.LearningSession({ perception: { scan: { rate_hz: 0 } } }), "config.perception.scan.rate_hz must be finite and > 0, got 0");
  throwsExactly(() => api.evaluateObject({ perception: { parzen: { grid: { cells: 4 } } } }), "config.perception.parzen.grid.cells must be odd, from 1 to 4001, got 4");
  // A field left out that clashes with one given: the message shows its default.
  throwsExactly(() => new api.LearningSession({ perception: { parzen: { grid: { cells: 11 } } } }), "config.perception.parzen.cut_cells must be smaller than grid.cells, got 15");
  throwsExactly(() => api.policyTable({ reject: 1 }), "request.reject must be in (0, 1), got 1");
  throwsExactly(() => api.policyTable({ max_count: 5000 }), "request.max_count must be <= 1000, got 5000");
  throwsExactly(() => api.replay({ prior: [0.5, 2], outcomes: [[1], [0]] }), "request.prior[1] must be finite and in [0, 1], got 2");
  throwsExactly(() => api.replay({ prior: [], outcomes: [] }), "request.prior must hold at least one arm, got an empty array");
  throwsExactly(() => api.replay({ prior: [0.5], outcomes: [[1]], params: { accept: 0 } }), "request.params.accept must be in (0, 1), got 0");
  throwsExactly(() => new api.BanditSession("pcb", { k: 2 }, [0.5]), "params.k must be in (0, 1), got 2");
  throwsExactly(() => new api.BanditSession("pcb", undefined, new Float64Array([0.5, Number.NaN])), "prior[1] must be finite and in [0, 1], got NaN");
  throwsExactly(() => new api.BanditSession("pcb", undefined, []), "prior must hold at least one arm, got an empty array");
});

test("an unknown object id or algorithm is answered with the names allowed", () => {
  const ids = api.objectIds().map((id) => JSON.stringify(id)).join(", ");
  throwsExactly(() => api.objectSpec("teapot"), `id must be one of ${ids}, got "teapot"`);
  throwsExactly(() => api.scan("teapot", 1), `objectId must be one of ${ids}, got "teapot"`);
  throwsExactly(() => api.pickMany("teapot", 882, 1, 1), `objectId must be one of ${ids}, got "teapot"`);
  throwsExactly(() => api.evaluateObject({ object: "teapot" }), `config.object must be one of ${ids}, got "teapot"`);
  throwsExactly(() => new api.LearningSession({ object: "Mug" }), `config.object must be one of ${ids}, got "Mug"`);
  throwsExactly(() => new api.BanditSession("greedy", undefined, [0.5]), 'algorithm must be one of "pcb", "ocb", "ocb-tight", "thompson", "uniform", "hdoc", "neighbour-pcb", got "greedy"');
});

test("errors in arguments name the argument, the value and what is allowed", () => {
  throwsExactly(() => api.objectSpec(undefined), "id must be a string, got undefined");
  throwsExactly(() => api.objectSpec(), "id must be a string, got undefined");
  throwsExactly(() => api.objectSpec(5), "id must be a string, got 5");
  throwsExactly(() => api.armToGrasp("5"), 'arm must be a whole number from 0 to 1763, got "5"');
  throwsExactly(() => api.armToGrasp(), "arm must be a whole number from 0 to 1763, got undefined");
  throwsExactly(() => api.armToGrasp(1764), "arm must be a whole number from 0 to 1763, got 1764");
  throwsExactly(() => api.armToGrasp(1e10), "arm must be a whole number from 0 to 1763, got 10000000000");
  throwsExactly(() => api.graspToArm(1, null, 0), "iy must be a whole number from 0 to 20, got null");
  throwsExactly(() => api.graspToArm(1, 0, 4), "orientation must be a whole number from 0 to 3, got 4");
  throwsExactly(() => api.scan({ object: "ruler" }, 1), "objectId must be a string, got an object");
  throwsExactly(() => api.scan("ruler"), "seed must be a whole number >= 0: a Number up to 2^53 - 1 (larger Numbers are not exact in JS) or a BigInt up to 2^64 - 1, got undefined");
  throwsExactly(() => api.pickTrial("ruler", [882], 1), "arm must be a whole number from 0 to 1763, got an array");
  throwsExactly(() => api.pickMany("ruler", 882, 1, "3"), 'trials must be a whole number >= 0, got "3"');
  throwsExactly(() => new api.BanditSession(), "algorithm must be a string, got undefined");
  throwsExactly(() => new api.BanditSession("pcb", undefined, "0.5"), 'prior must be an array of numbers (Array, Float64Array or Float32Array), got "0.5"');
  throwsExactly(() => new api.BanditSession("pcb", undefined, [0.5, null]), "prior[1] must be a number, got null");
  const s = new api.BanditSession("pcb", undefined, [0.9, 0.5]);
  throwsExactly(() => s.observe(1, true), "arm 1 was observed but the algorithm asked for arm 0");
  throwsExactly(() => s.observe(2, true), "arm must be a whole number from 0 to 1, got 2");
  throwsExactly(() => s.observe(0, "yes"), 'success must be true or false, got "yes"');
  throwsExactly(() => s.arm(-1), "arm must be a whole number from 0 to 1, got -1");
  const l = new api.LearningSession({ object: "ruler" });
  throwsExactly(() => l.step("yes"), 'recordPoses must be true or false, got "yes"');
  throwsExactly(() => l.checkArm(882, -1), "picks must be a whole number >= 0, got -1");
  throwsExactly(() => l.checkArm(1764, 1), "arm must be a whole number from 0 to 1763, got 1764");
  // The session that saw the bad input goes on.
  s.observe(0, true);
  assert.equal(s.pulls, 1);
  assert.equal(l.step(false).index, 0);
  s.free();
  l.free();
});

test("an observation after the search has ended says so", () => {
  const s = new api.BanditSession("pcb", { max_tries: 1 }, [0.9]);
  s.observe(0, false);
  assert.equal(s.nextArm(), undefined);
  throwsExactly(() => s.observe(0, true), "arm 0 was observed but the search has ended: no arm is due");
  s.free();
});

test("a method called after free() says the object was freed, one called on no instance says so, and free() twice is harmless", () => {
  const s = new api.BanditSession("pcb", undefined, [0.9, 0.5]);
  s.free();
  throwsExactly(() => s.nextArm(), "this BanditSession was freed: nextArm() cannot be used after free() (create a new BanditSession)");
  throwsExactly(() => s.pulls, "this BanditSession was freed: pulls cannot be used after free() (create a new BanditSession)");
  throwsExactly(() => s.successes(), "this BanditSession was freed: successes() cannot be used after free() (create a new BanditSession)");
  s.free();
  const l = new api.LearningSession({ object: "ruler" });
  const scan = l.scan();
  l.free();
  throwsExactly(() => l.runToDecision(), "this LearningSession was freed: runToDecision() cannot be used after free() (create a new LearningSession)");
  assert.equal(scan.prior().length, 1764, "a scan taken from a session outlives it");
  scan.free();
  throwsExactly(() => scan.readings, "this Scan was freed: readings cannot be used after free() (make a new one with scan() or LearningSession.scan())");
  // A method or getter called on something that is no instance of its class (a method taken off its object).
  const live = new api.BanditSession("pcb", undefined, [0.5]);
  const nextArm = live.nextArm;
  throwsExactly(() => nextArm(), "nextArm() must be used on a BanditSession, got undefined");
  throwsExactly(() => Object.getOwnPropertyDescriptor(api.BanditSession.prototype, "pulls").get.call({}), "pulls must be used on a BanditSession, got another object");
  throwsExactly(() => api.LearningSession.prototype.step.call(live), "step() must be used on a LearningSession, got another object");
  assert.equal(live.nextArm(), 0, "the session itself still works");
  live.free();
  // Symbol.dispose (`using`) is free().
  if (Symbol.dispose) {
    const d = new api.BanditSession("pcb", undefined, [0.5]);
    d[Symbol.dispose]();
    throwsExactly(() => d.nextArm(), "this BanditSession was freed: nextArm() cannot be used after free() (create a new BanditSession)");
  }
});

test("seeds: Numbers up to 2^53 - 1, BigInts up to 2^64 - 1", () => {
  const prior = Array.from({ length: 30 }, (_, i) => (i + 1) / 31);
  const pulls = (seed) => {
    const s = new api.BanditSession("thompson", { max_tries: 12 }, prior, seed);
    const arms = [];
    for (let arm = s.nextArm(); arm !== undefined; arm = s.nextArm()) {
      s.observe(arm, arm % 3 === 0);
      arms.push(arm);
    }
    s.free();
    return arms;
  };
  throwsExactly(() => pulls(2 ** 60), "seed must be a whole number >= 0: a Number up to 2^53 - 1 (larger Numbers are not exact in JS) or a BigInt up to 2^64 - 1, got 1152921504606847000");
  throwsExactly(() => pulls(-1), "seed must be a whole number >= 0: a Number up to 2^53 - 1 (larger Numbers are not exact in JS) or a BigInt up to 2^64 - 1, got -1");
  throwsExactly(() => pulls(2n ** 64n), "seed must be a whole number >= 0: a Number up to 2^53 - 1 (larger Numbers are not exact in JS) or a BigInt up to 2^64 - 1, got 18446744073709551616n");
  throwsExactly(() => pulls("7"), 'seed must be a whole number >= 0: a Number up to 2^53 - 1 (larger Numbers are not exact in JS) or a BigInt up to 2^64 - 1, got "7"');
  assert.deepEqual(pulls(Number.MAX_SAFE_INTEGER), pulls(BigInt(Number.MAX_SAFE_INTEGER)), "a Number and a BigInt of one value are one seed");
  assert.deepEqual(pulls(2n ** 60n), pulls(2n ** 60n), "a BigInt seed is deterministic");
  assert.notDeepEqual(pulls(2n ** 60n), pulls(2n ** 60n + 1n), "and reaches the algorithm whole");
  assert.deepEqual(pulls(undefined), pulls(0), "the default seed is 0");
  // In configs too; the study report gives a BigInt seed back as it came.
  const report = api.runStudy({ runs: 2, seed: 2n ** 63n });
  assert.equal(report.seed, 2n ** 63n);
  assert.equal(api.runStudy({ runs: 2, seed: 5n }).seed, 5);
  throwsExactly(() => api.runStudy({ seed: 2 ** 60 }), "config.seed must be a whole number >= 0: a Number up to 2^53 - 1 (larger Numbers are not exact in JS) or a BigInt up to 2^64 - 1, got 1152921504606847000");
  throwsExactly(() => api.runStudy({ seed: -1n }), "config.seed must be a whole number >= 0: a Number up to 2^53 - 1 (larger Numbers are not exact in JS) or a BigInt up to 2^64 - 1, got -1n");
  assert.equal(api.scan("ruler", 2n ** 62n).readings > 0, true);
});

test("init() exists in the Node entry too and resolves to the API", async () => {
  // `import init, * as gb from "grasp-bandit"; await init();`, the browser habit, works in Node.
  assert.equal(typeof api.default, "function", "a default export");
  const ready = await api.default();
  assert.equal(ready.version(), api.version());
  assert.equal(ready.gridInfo().arm_count, 1764);
});

test("the Prior and Marginal rounds of a session's checks are evaluateObject's columns", () => {
  const picks = api.protocolInfo().check_picks;
  // The ruler learns a new grasp (a Marginal round of its own); the whiteout keeps its first one.
  for (const object of ["ruler", "whiteout"]) {
    const config = { object, seed: 1 };
    const row = api.evaluateObject(config);
    const l = new api.LearningSession(config);
    assert.equal(l.keepsFirstGrasp(), undefined, "undecided");
    const decision = l.runToDecision();
    const prior = l.checkArm(l.priorBestArm(), picks);
    const marginal = l.keepsFirstGrasp() ? prior : l.checkArm(decision.arm, picks, true);
    assert.equal(l.keepsFirstGrasp(), object === "whiteout", `${object} keeps its first grasp`);
    assert.deepEqual([prior, marginal], [row.prior, row.marginal], object);
    throwsExactly(() => l.checkArm(decision.arm, picks, 1), "marginal must be true or false, got 1");
    l.free();
  }
});
