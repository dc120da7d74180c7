// Bandits through the npm package: stepped sessions, replay and the study give exactly what the native CLI
// gives for the same input and seed; sessions do not leak.
import test from "node:test";
import assert from "node:assert/strict";
import { cliJson, firstDifference, installPackage, skipWithoutCli } from "./helpers.mjs";

const { api } = await installPackage();
const params = api.paperParams();

/** A deterministic pseudo-random reward table: outcomes[arm][j] for the j-th pull of arm. */
function outcomesFor(arms, pullsPerArm, seed) {
  let x = seed >>> 0 || 1;
  const next = () => ((x ^= x << 13), (x ^= x >>> 17), (x ^= x << 5), (x >>> 0) / 2 ** 32);
  const rate = Array.from({ length: arms }, () => next());
  return rate.map((p) => Array.from({ length: pullsPerArm }, () => (next() < p ? 1 : 0)));
}

/** Drives a BanditSession on recorded outcomes, as `replay` does. */
function drive(algorithm, prior, outcomes, seed) {
  const session = new api.BanditSession(algorithm, params, prior, seed);
  const pulls = [];
  const used = new Array(prior.length).fill(0);
  try {
    for (let arm = session.nextArm(); arm !== undefined; arm = session.nextArm()) {
      const success = outcomes[arm][used[arm]++] === 1;
      session.observe(arm, success);
      pulls.push(arm);
      const s = session.successes(), f = session.failures();
      assert.equal(s.length, prior.length);
      assert.equal(s[arm] + f[arm], used[arm], "per-arm counts follow every step");
    }
    return { pulls, decision: session.decision(), decisions: session.decisions() };
  } finally {
    session.free();
  }
}

const prior = Array.from({ length: 40 }, (_, i) => ((i * 37) % 40) / 40 + 0.01);
const outcomes = outcomesFor(prior.length, 60, 12345);

for (const algorithm of ["pcb", "ocb", "ocb-tight", "thompson", "uniform", "hdoc", "neighbour-pcb"]) {
  test(`${algorithm}: a stepped session, replay() and the CLI's replay agree`, { skip: skipWithoutCli }, () => {
    const request = { algorithm, params, prior, outcomes, seed: 99 };
    const stepped = drive(algorithm, prior, outcomes, 99);
    const replayed = api.replay(request);
    assert.deepEqual({ pulls: stepped.pulls, decision: stepped.decision }, replayed);
    const native = cliJson(["replay", "--input", "-", "--json"], JSON.stringify(request));
    assert.equal(firstDifference(replayed, native), null);
    assert.ok(["continue", "accept", "reject"].includes(stepped.decisions[0]));
  });
}

test("the study in wasm is the CLI's study for the same seed", { skip: skipWithoutCli }, () => {
  const config = { runs: 30, seed: 7, family: "paper20", params };
  const seen = [];
  const report = api.runStudy(config, (done, total) => seen.push([done, total]));
  assert.deepEqual(seen.at(-1), [30, 30]);
  assert.equal(seen.length, 30);
  const native = cliJson(["study", "--runs", "30", "--seed", "7", "--json"]);
  assert.equal(firstDifference(report, native), null);
});

test("a progress callback that throws stops the study with its message", () => {
  const config = { runs: 5, seed: 1, family: "uniform50", params };
  assert.throws(() => api.runStudy(config, () => { throw new Error("stop here"); }), /progress callback threw: stop here/);
  assert.equal(api.runStudy(config).runs, 5);
});

test("the policy table matches the CLI's", { skip: skipWithoutCli }, () => {
  const table = api.policyTable({ k: 0.7, accept: 0.7, reject: 0.95, epsilon: 0.2, max_count: 12 });
  const native = cliJson(["policy", "--k", "0.7", "--accept", "0.7", "--reject", "0.95", "--epsilon", "0.2", "--max-count", "12", "--json"]);
  assert.equal(firstDifference(table, native), null);
});

test("creating and freeing 1000 sessions does not grow wasm memory", () => {
  const bigPrior = new Float64Array(1764).map((_, i) => (i % 97) / 97);
  const cycle = (n) => {
    for (let i = 0; i < n; i++) {
      const s = new api.BanditSession("pcb", params, bigPrior, i);
      s.observe(s.nextArm(), i % 2 === 0);
      s.free();
    }
  };
  cycle(50); // warm the allocator
  const before = api.wasmMemoryBytes();
  cycle(1000);
  assert.equal(api.wasmMemoryBytes(), before, "memory grew over 1000 create/free cycles");

  // The measurement can see a leak: sessions kept alive do grow memory.
  const kept = Array.from({ length: 300 }, (_, i) => new api.BanditSession("pcb", params, bigPrior, i));
  assert.ok(api.wasmMemoryBytes() > before, "keeping 300 sessions must grow memory");
  for (const s of kept) s.free();
});
