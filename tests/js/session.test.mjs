// A learning session through the npm package: scan, prior, simulated picks until the bandit decides;
// deterministic in its seed.
import test from "node:test";
import assert from "node:assert/strict";
import { cliJson, firstDifference, installPackage, skipWithoutCli } from "./helpers.mjs";

const { api } = await installPackage();

test("a learning session steps to a decision, the same way twice for one seed", () => {
  const run = () => {
    const session = new api.LearningSession({ object: "ruler", algorithm: "pcb", params: api.paperParams(), seed: 3 });
    try {
      assert.equal(session.prior().length, 1764);
      const first = session.step(true);
      assert.equal(first.index, 0);
      assert.equal(first.arm, session.priorBestArm(), "PCB tries the prior's favourite first");
      assert.ok(first.record.poses.length > 0, "poses over time are recorded when asked");
      const events = [first];
      for (let e = session.step(false); e !== undefined; e = session.step(false)) events.push(e);
      const decision = session.decision();
      assert.ok(["accepted", "budget", "exhausted"].includes(decision.kind));
      const [successes, picks] = session.training();
      assert.equal(picks, events.length);
      assert.equal(successes, events.filter((e) => e.record.success).length);
      return { arms: events.map((e) => e.arm), decision };
    } finally {
      session.free();
    }
  };
  assert.deepEqual(run(), run());
});

test("the object catalog and object specs", () => {
  const ids = api.objectIds();
  assert.equal(api.objects().length, ids.length);
  const spec = api.objectSpec(ids[0]);
  assert.equal(spec.id, ids[0]);
  assert.ok(spec.parts.length > 0 && typeof spec.parts[0].shape.kind === "string");
  assert.throws(() => api.objectSpec("no-such-object"), (e) => e instanceof Error && /no-such-object/.test(e.message));
});

test("a learning session's Table 1 row is the native CLI's for the same seed", { skip: skipWithoutCli }, () => {
  // evaluateObject runs the whole protocol in wasm: scan, 10 Prior picks, training to a decision, 10 Marginal
  // picks; `grasp-bandit table1` runs the same rows natively.
  const native = cliJson(["table1", "--seed", "3", "--objects", "whiteout,ruler", "--json"]);
  const rows = [];
  for (const row of native.objects) {
    const wasm = api.evaluateObject({ object: row.id, algorithm: "pcb", params: api.paperParams(), seed: 3 });
    assert.deepEqual(wasm, row, row.id);
    rows.push(wasm);
  }
  // The table of those rows, as the demo's Table 1 view asks for it (rows in the order they finished): the
  // CLI's whole document body, block order, totals, block rates and agreement counts.
  const report = api.table1Report([...rows].reverse(), { algorithm: "pcb", seed: 3 });
  assert.equal(firstDifference(report, native), null);
});

test("paperTable1 is the paper's table in its order with each row's catalog object; table1Report refuses bad rows", () => {
  const paper = api.paperTable1();
  const ids = api.objectIds();
  assert.equal(paper.length, ids.length);
  assert.deepEqual(paper.map((p) => p.id).sort(), [...ids].sort());
  assert.deepEqual(paper[0], { id: "brush", name: "Brush", block: "no_change", prior: [10, 10], training: [3, 3], marginal: [10, 10] });
  const blocks = api.protocolInfo().blocks.map((b) => b.block);
  assert.deepEqual(blocks, ["no_change", "improved", "little_change"]);
  // The paper's rows come block by block, in the protocol's order of the blocks.
  const order = paper.map((p) => blocks.indexOf(p.block));
  assert.deepEqual(order, [...order].sort((a, b) => a - b));
  // The report is plain data, as the CLI's JSON: objects (not Maps), a missing interval null.
  const row = api.evaluateObject({ object: "shoe", seed: 1 });
  const report = api.table1Report([row], { seed: 1 });
  assert.equal(Object.getPrototypeOf(report), Object.prototype);
  assert.deepEqual(report.objects, [row]);
  assert.equal(report.over_seeds.agreement.objects, 1);
  assert.equal(report.over_seeds.prior_rate.ci95, null, "no interval over one seed");
  assert.throws(() => api.table1Report([row, row]), /rows\[1\]\.id must be each object once, got "shoe" a second time/);
  assert.throws(() => api.table1Report("rows"), /rows.*an array of evaluateObject\(\) rows/);
  assert.throws(() => api.table1Report([{ id: "ruler" }]), /rows\[0\]\./);
});

test("round objects simulate as natively: the packing tape's picks and the gyro bowl's Table 1 row", { skip: skipWithoutCli }, () => {
  // These two diverged from native (18/20 against 7/20 picks on the tape) while std's acos/cos, the system
  // libm natively, gave their near-symmetric inertia a different principal frame (vendor/glamx/PATCHED.md).
  // The package is built with wasm SIMD, the wasm-pack tests without: this checks the shipped build.
  const native = cliJson(["pick", "--object", "packing-tape", "--arm", "1218", "--seed", "100", "--trials", "20", "--json"]);
  const wasm = api.pickMany("packing-tape", 1218, 100, 20);
  assert.equal(wasm.successes, native.successes);
  assert.deepEqual(
    wasm.trials.map((t) => [t.success, t.stage, t.reason ?? null]),
    native.trials.map((t) => [t.success, t.stage, t.reason]),
  );
  const rows = cliJson(["table1", "--seed", "1", "--objects", "gyro-bowl,round-salt-shaker,sippy-cup", "--json"]);
  for (const row of rows.objects) {
    assert.deepEqual(api.evaluateObject({ object: row.id, algorithm: "pcb", params: api.paperParams(), seed: 1 }), row, row.id);
  }
});

test("object_override scales the object's mass: the far grasp of a heavier ruler twists out; factors out of range are refused", () => {
  // The ruler lies along x, the fingers close across it at orientation 2; cell (3, 10) is 7 cm from its
  // centre (tests/physics_behaviour.rs: held 40/40 there at the catalog's 34 g, 0/40 at three times that).
  const far = api.graspToArm(3, 10, 2);
  const held = (override) => {
    const session = new api.LearningSession({ object: "ruler", seed: 2, ...(override && { object_override: override }) });
    try {
      return session.checkArm(far, 10)[0];
    } finally {
      session.free();
    }
  };
  const catalog = held(undefined);
  assert.equal(held({ mass_factor: 1 }), catalog, "a factor of 1 changes nothing");
  const heavy = held({ mass_factor: 3 });
  assert.ok(catalog >= 8 && heavy <= 3, `7 cm off the centre: ${catalog}/10 at 34 g, ${heavy}/10 at three times`);
  for (const bad of [5, 0.1, -1]) {
    assert.throws(() => new api.LearningSession({ object: "ruler", object_override: { mass_factor: bad } }),
      new RegExp(`config\\.object_override\\.mass_factor must be from 0\\.25 to 4, got ${bad}`));
  }
  assert.throws(() => api.evaluateObject({ object: "ruler", object_override: { mass: 2 } }), /object_override/);
});

test("the what-if's facts: objectOverrideTable, protocolInfo's what_if_picks, rateInterval's Wilson interval", () => {
  const [row, ...more] = api.objectOverrideTable();
  assert.equal(more.length, 0);
  assert.deepEqual({ ...row, meaning: typeof row.meaning }, { name: "mass_factor", unit: "", default: 1, lo: 0.25, hi: 4, meaning: "string" });
  assert.equal(row.default, api.configDefaults().session.object_override.mass_factor);
  assert.equal(api.protocolInfo().what_if_picks, 2 * api.protocolInfo().check_picks);
  // Wilson's 95 % interval, by its formula (z = 1.96): 10 of 20 is [0.2993, 0.7007], 0 of 20 [0, 0.1611].
  const close = (a, b) => Math.abs(a - b) < 1e-4;
  const half = api.rateInterval(10, 20);
  assert.ok(half.rate === 0.5 && close(half.low, 0.2993) && close(half.high, 0.7007), JSON.stringify(half));
  const none = api.rateInterval(0, 20);
  assert.ok(none.low === 0 && close(none.high, 0.1611), JSON.stringify(none));
  assert.deepEqual(api.rateInterval(0, 0), { rate: 0, low: 0, high: 1 });
  assert.throws(() => api.rateInterval(21, 20), /successes must be a whole number from 0 to picks \(20\), got 21/);
  assert.throws(() => api.rateInterval("1", 20), /successes must be a whole number >= 0, got "1"/);
});
