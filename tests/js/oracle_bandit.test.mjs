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
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, runs: 1 } }, /runs = 1/);
  throws({ maps: [map("ruler"), map("triangle-block")], config: { ...config, algorithms: ["greedy"] } }, /.+/);
  assert.throws(() => api.oracleBandit({ maps: [map("ruler"), map("triangle-block")], config }, () => {
    throw new Error("stop here");
  }), /progress callback threw: stop here/);
  assert.equal(api.oracleBandit({ maps: [map("ruler"), map("triangle-block")], config }).objects.length, 2);
});
