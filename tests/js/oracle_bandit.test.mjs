// The oracle bandit through the npm package: the maps are passed in as parsed JSON files, the report is the
// native CLI's for the same maps and config, and bad input throws a JS Error.
import test from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { cliJson, firstDifference, installPackage, repoRoot, skipWithoutCli } from "./helpers.mjs";

const { api } = await installPackage();
const map = (id) => JSON.parse(readFileSync(join(repoRoot, "data", "oracle", `${id}.json`), "utf8"));

test("oracleBandit gives the CLI's report for the same maps and config", { skip: skipWithoutCli }, () => {
  const ids = ["ruler", "triangle-block"];
  const native = cliJson([
    "oracle-bandit", "--oracle-dir", join(repoRoot, "data", "oracle"), "--objects", ids.join(","),
    "--runs", "5", "--seed", "2", "--algorithms", "pcb,neighbour-pcb,ocb", "--json",
  ]);
  const seen = [];
  const wasm = api.oracleBandit({ maps: ids.map(map), config: native.config }, (done, total) => seen.push([done, total]));
  assert.equal(firstDifference(wasm, native), null);
  assert.deepEqual(seen.at(-1), [6, 6], "progress after each algorithm on each object");
});

test("oracleBandit reports per algorithm with intervals and throws on bad input", () => {
  const config = { ...api.defaultOracleBanditConfig(), runs: 4, algorithms: ["pcb", "neighbour-pcb"] };
  const report = api.oracleBandit({ maps: [map("ruler"), map("triangle-block")], config });
  assert.deepEqual(report.algorithms.map((a) => a.algorithm), ["pcb", "neighbour-pcb"]);
  for (const a of report.algorithms) {
    assert.ok(a.learned_rate.mean >= 0 && a.learned_rate.mean <= 1 && a.learned_rate.half_width >= 0);
    assert.equal(a.objects.length, 2);
  }
  const throws = (request, pattern) =>
    assert.throws(() => api.oracleBandit(request), (e) => e instanceof Error && pattern.test(e.message));
  throws({ maps: [], config }, /no oracle maps/);
  throws({ maps: [map("ruler")], config }, /at least two objects/);
  throws({ maps: [map("ruler"), { object: "ruler", rates: { 1: 2 } }], config }, /rate 2 of arm 1/);
  throws({ maps: [map("ruler"), map("ruler")], config }, /two oracle maps of ruler/);
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, runs: 1 } }, /^request\.config\.runs must be from 2 to 1000000 \(an interval needs two runs\), got 1$/);
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, algorithms: ["greedy"] } }, /^request\.config\.algorithms\[0\] must be one of "pcb", .*got "greedy"$/);
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, run: 3 } }, /^request\.config has no field "run"; its fields are algorithms, runs, /);
  throws({ config }, /^request\.maps must be given \(it has no default\), got undefined$/);
  throws({ maps: [{ object: "ruler" }] }, /^request\.maps\[0\]\.rates must be given, got undefined$/);
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, algorithms: [] } }, /^request\.config\.algorithms must name at least one algorithm, got an empty array$/);
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, params: { k: 0 } } }, /^request\.config\.params\.k must be in \(0, 1\), got 0$/);
  throws({ maps: [map("ruler"), { ...map("triangle-block"), object: "teapot" }], config }, /^request\.maps\[1\]\.object must be one of "brush", .*, got "teapot"$/);
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, kernel: {} } }, /^request\.config\.kernel must be one of "held-out", "default", "fixed", got an object$/);
  assert.throws(() => api.oracleBandit({ maps: [map("ruler"), map("triangle-block")], config }, "progress"), (e) => e instanceof Error && e.message === 'progress must be a function, got "progress"');
  assert.throws(() => api.oracleBandit({ maps: [map("ruler"), map("triangle-block")], config }, () => {
    throw new Error("stop here");
  }), /progress callback threw: stop here/);
  assert.equal(api.oracleBandit({ maps: [map("ruler"), map("triangle-block")], config }).objects.length, 2);
});

test("a partial config takes the defaults; a kernel may be given as weights", () => {
  const maps = [map("ruler"), map("triangle-block")];
  const report = api.oracleBandit({ maps, config: { runs: 2, algorithms: ["neighbour-pcb"] } });
  assert.deepEqual(report.config, { ...api.defaultOracleBanditConfig(), runs: 2, algorithms: ["neighbour-pcb"] });
  const weights = { success: 1, failure: -1 };
  const kernel = { along: weights, across: weights, oblique: weights, turned: weights };
  const fixed = api.oracleBandit({ maps, config: { runs: 2, algorithms: ["neighbour-pcb"], kernel: { fixed: kernel } } });
  assert.deepEqual(fixed.config.kernel, { fixed: kernel });
  assert.ok(fixed.objects.every((o) => JSON.stringify(o.kernel) === JSON.stringify(kernel)), "every object runs with the given kernel");
  assert.throws(() => api.oracleBandit({ maps, config: { kernel: "fitted" } }), (e) => e instanceof Error && /^request\.config\.kernel must be /.test(e.message));
  assert.throws(() => api.oracleBandit({ maps, config: { kernel: { fixed: 3 } } }), (e) => e instanceof Error && /^request\.config\.kernel/.test(e.message));
});

test("protocolInfo gives the Table 1 protocol's check picks, the count evaluateObject checks with", () => {
  const { check_picks } = api.protocolInfo();
  assert.ok(Number.isInteger(check_picks) && check_picks > 0);
  const row = api.evaluateObject({ object: "ruler", seed: 1 });
  assert.equal(row.prior[1], check_picks);
  assert.equal(row.marginal[1], check_picks);
});

test("oracleMap lays a map out by grasp arm; bad maps throw", () => {
  const file = map("ruler");
  const m = api.oracleMap(file);
  const { arm_count } = api.gridInfo();
  assert.equal(m.object, "ruler");
  assert.equal(m.rates.length, arm_count);
  assert.equal(m.covered.length, arm_count);
  assert.equal(m.arms, Object.keys(file.rates).length);
  assert.equal(m.covered.filter(Boolean).length, m.arms);
  for (let arm = 0; arm < arm_count; arm++) {
    const rate = file.rates[String(arm)];
    assert.equal(m.covered[arm], rate !== undefined, `arm ${arm} covered`);
    assert.equal(m.rates[arm], rate ?? 0, `arm ${arm} rate`);
  }
  const best = Math.max(...Object.values(file.rates));
  assert.equal(m.best_rate, best);
  assert.equal(m.best_arm, Math.min(...Object.entries(file.rates).filter(([, r]) => r === best).map(([a]) => Number(a))), "ties to the lower id");
  const throws = (value, pattern) => assert.throws(() => api.oracleMap(value), (e) => e instanceof Error && pattern.test(e.message));
  throws(42, /^map must be an object, got 42$/);
  throws({ object: "ruler" }, /^map\.rates must be given, got undefined$/);
  throws({ object: "ruler", rates: { 0: "0.5" } }, /^map\.rates\.0 must be a number, got "0\.5"$/);
  throws({ object: "ruler", rates: {} }, /it has no arms/);
  throws({ object: "ruler", rates: { 0: -0.1 } }, /rate -0.1 of arm 0 must be in \[0, 1\]/);
  throws({ object: "ruler", rates: { 0: 0.5 } }, /do not fill the cells ix 0 to 0, iy 0 to 0 in all 4 orientations$/);
  throws({ object: "ruler", rates: 5 }, /^map\.rates must be an object, got 5$/);
  throws(new Map([["object", "ruler"]]), /^map must be an object, got a Map$/);
  assert.equal(api.oracleMap(file).arms, m.arms, "the module still works");
});

/** Run `run` of `algorithm` on `object`, stepped to its end: its pulls and its protocol result. */
function stepped(bench, object, algorithm, run) {
  const session = bench.session(object, algorithm, run);
  try {
    assert.equal(session.algorithm, algorithm);
    const pulls = [];
    for (let e; (e = session.step());) pulls.push(e);
    assert.equal(session.step(), undefined, "no pull after the decision");
    return { pulls, result: session.finish(), session: { successes: session.successes(), failures: session.failures(), decision: session.decision() } };
  } finally {
    session.free();
  }
}

test("an OracleSession stepped to its end is the run oracleBandit counts; its arrays are by grasp arm", () => {
  const maps = [map("ruler"), map("triangle-block")];
  const runs = 3;
  const config = { ...api.defaultOracleBanditConfig(), runs, seed: 4, algorithms: ["pcb", "neighbour-pcb", "thompson"] };
  const report = api.oracleBandit({ maps, config });
  const bench = new api.OracleBench({ maps, config });
  try {
    assert.deepEqual(bench.objects(), report.objects.map((o) => o.id), "catalog order, as the report");
    const { arm_count } = api.gridInfo();
    for (const a of report.algorithms) {
      for (const o of a.objects) {
        const object = report.objects.find((x) => x.id === o.id);
        let rates = 0, picks = 0;
        for (let run = 0; run < runs; run++) {
          const { pulls, result, session } = stepped(bench, o.id, a.algorithm, run);
          assert.equal(result.prior_arm, object.prior_arm, "the Prior column's arm is the report's");
          assert.deepEqual(result.training, [pulls.filter((p) => p.success).length, pulls.length]);
          assert.deepEqual(pulls.map((p) => p.index), pulls.map((_, i) => i));
          assert.deepEqual(pulls.at(-1).decision, result.decision, "the last pull carries the decision");
          assert.deepEqual(session.decision, result.decision);
          // Per-arm evidence, by grasp arm id: exactly the pulls'.
          assert.equal(session.successes.length, arm_count);
          const S = new Array(arm_count).fill(0), F = new Array(arm_count).fill(0);
          for (const p of pulls) (p.success ? S : F)[p.arm] += 1;
          assert.deepEqual([...session.successes], S);
          assert.deepEqual([...session.failures], F);
          rates += result.learned_rate;
          picks += result.training[1];
        }
        // The report's per-object means are over these very runs.
        assert.ok(Math.abs(rates / runs - o.learned_rate.mean) < 1e-12, `${a.algorithm} on ${o.id}: learned rate`);
        assert.ok(Math.abs(picks / runs - o.training_picks.mean) < 1e-12, `${a.algorithm} on ${o.id}: training picks`);
      }
    }
    // The session keeps its own copy of the map: it outlives the bench.
    const s = bench.session("ruler", "pcb", 0);
    bench.free();
    assert.ok(s.step());
    assert.equal(s.prior().length, arm_count);
    assert.equal(s.priorArm, report.objects.find((x) => x.id === "ruler").prior_arm);
    s.free();
  } finally {
    bench.free();
  }
});

test("bad benches and sessions throw a JS Error and the module keeps working", () => {
  const maps = [map("ruler"), map("triangle-block")];
  const throws = (f, pattern) => assert.throws(f, (e) => e instanceof Error && pattern.test(e.message));
  throws(() => new api.OracleBench({ maps: [map("ruler")] }), /at least two objects/);
  throws(() => new api.OracleBench({ maps: [] }), /no oracle maps/);
  throws(() => new api.OracleBench({ maps: [map("ruler"), map("ruler")] }), /two oracle maps of ruler/);
  throws(() => new api.OracleBench({ maps: [{ ...map("ruler"), object: "teapot" }, map("ruler")] }), /teapot/);
  const bench = new api.OracleBench({ maps });
  try {
    throws(() => bench.session("mug", "pcb", 0), /^object must be one of "triangle-block", "ruler" \(the objects of this bench\), got "mug"$/);
    throws(() => bench.session("ruler", "greedy", 0), /^algorithm must be one of "pcb", .*, got "greedy"$/);
    throws(() => bench.session("ruler", "pcb", -1), /run/);
    throws(() => bench.session("ruler", "pcb", 1.5), /run/);
    throws(() => bench.session(7, "pcb", 0), /object/);
    const s = bench.session("ruler", "pcb", 0);
    s.free();
    throws(() => s.step(), /this OracleSession was freed/);
  } finally {
    bench.free();
  }
  throws(() => bench.objects(), /this OracleBench was freed/);
  const again = new api.OracleBench({ maps });
  assert.equal(again.objects().length, 2);
  again.free();
});
