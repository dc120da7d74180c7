// Times pick trials in wasm (the npm package in Node) against the native CLI on the same cases and seeds
// (the cases of benches/trial.rs), checks that both give the same records, and prints the wasm / native
// ratio and simulated seconds per wall second.
// Usage: node scripts/bench-wasm-trial.mjs [--trials 20] [--pkg DIR]
//   needs pkg/ (scripts/build-pkg.sh) and the release CLI (cargo build --release --features cli);
//   --pkg times another build of the package (a copy of pkg/, to compare two builds alternately);
//   GRASP_BANDIT_CLI overrides the CLI path.
import { spawnSync, execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
import { join, resolve, dirname } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = resolve(dirname(fileURLToPath(import.meta.url)), "..");
const i = process.argv.indexOf("--trials");
const trials = Number(i > 0 ? process.argv[i + 1] : 20);
const p = process.argv.indexOf("--pkg");
const pkgDir = p > 0 ? resolve(process.argv[p + 1]) : join(root, "pkg");
const targetDir = JSON.parse(execFileSync("cargo", ["metadata", "--format-version", "1", "--no-deps"], { cwd: root, encoding: "utf8" })).target_directory;
const cli = process.env.GRASP_BANDIT_CLI ?? join(targetDir, "release", "grasp-bandit");
if (!existsSync(cli)) throw new Error(`${cli} not found: cargo build --release --features cli`);
if (!existsSync(join(pkgDir, "node.mjs"))) throw new Error(`${pkgDir}/node.mjs not found: scripts/build-pkg.sh`);
const api = await import(pathToFileURL(join(pkgDir, "node.mjs")).href);

const arm = (ix, iy, o) => (iy * 21 + ix) * 4 + o;
const cases = [
  ["garlic-press", arm(10, 10, 2), "full successful trial"],
  ["triangle-block", arm(10, 10, 0), "early failure (sloped faces)"],
  ["ruler", arm(10, 10, 2), "success on a thin edge"],
];
const seed = 10000;
let allSame = true;
let wasmTotal = 0;
let nativeTotal = 0;
for (const [object, a, what] of cases) {
  api.pickMany(object, a, 0, 1); // warm-up: compile and tier up
  let t0 = performance.now();
  const wasmReport = api.pickMany(object, a, seed, trials);
  const wasmMs = performance.now() - t0;
  let simulatedS = 0;
  for (let k = 0; k < trials; k++) simulatedS += api.pickTrial(object, a, seed + k).simulated_s;
  t0 = performance.now();
  const run = spawnSync(cli, ["pick", "--object", object, "--arm", String(a), "--seed", String(seed), "--trials", String(trials), "--json"], { encoding: "utf8" });
  const nativeMs = performance.now() - t0;
  if (run.status !== 0) throw new Error(`CLI failed: ${run.stderr}`);
  const native = JSON.parse(run.stdout);
  // serde-wasm-bindgen leaves a `None` reason out where serde_json writes null.
  const plain = (trials) => JSON.stringify(trials.map((t) => ({ ...t, reason: t.reason ?? null })));
  const same = plain(wasmReport.trials) === plain(native.trials);
  allSame &&= same;
  wasmTotal += wasmMs;
  nativeTotal += nativeMs;
  console.log(
    `${object} arm ${a} (${what}): ${trials} trials, ${wasmReport.successes} successes; ` +
      `wasm ${(wasmMs / trials).toFixed(1)} ms/trial (${(simulatedS / (wasmMs / 1000)).toFixed(0)} simulated s per wall s), ` +
      `native ${(nativeMs / trials).toFixed(1)} ms/trial incl. process start; ratio ${(wasmMs / nativeMs).toFixed(2)}; same records: ${same}`,
  );
}
console.log(`all cases: wasm ${wasmTotal.toFixed(0)} ms, native ${nativeTotal.toFixed(0)} ms, ratio ${(wasmTotal / nativeTotal).toFixed(2)}; same records: ${allSame}`);
if (!allSame) process.exit(1);
