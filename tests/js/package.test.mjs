// The npm package as a user gets it: packed, installed into a fresh project, imported from Node 20 ESM, and
// its TypeScript declarations checked by tsc against a consumer's code.
import test from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { installPackage, pkgDir, repoRoot } from "./helpers.mjs";

const { api, packInfo, project } = await installPackage();

test("the package has its name, version, licences, repository, types and README", () => {
  const manifest = JSON.parse(readFileSync(join(pkgDir, "package.json"), "utf8"));
  assert.equal(packInfo.name, "grasp-bandit");
  assert.match(packInfo.version, /^\d+\.\d+\.\d+/);
  assert.equal(manifest.license, "MIT OR Apache-2.0");
  assert.equal(manifest.repository.url, "git+https://github.com/grasp-bandit/grasp-bandit.git");
  assert.ok(manifest.description.length > 0);
  const files = packInfo.files.map((f) => f.path);
  for (const f of ["README.md", "LICENSE-MIT", "LICENSE-APACHE", "index.d.ts", "grasp_bandit.d.ts", "grasp_bandit.js",
    "grasp_bandit_bg.wasm", "node.mjs", "web.mjs", "freed.mjs", "package.json"]) {
    assert.ok(files.includes(f), `${f} is in the tarball`);
  }
  assert.deepEqual(manifest.exports["."], { types: "./index.d.ts", node: "./node.mjs", default: "./web.mjs" });
  for (const licence of ["LICENSE-MIT", "LICENSE-APACHE"]) {
    assert.equal(readFileSync(join(pkgDir, licence), "utf8"), readFileSync(join(repoRoot, licence), "utf8"));
  }
  const readme = readFileSync(join(pkgDir, "README.md"), "utf8");
  assert.match(readme, /npm install grasp-bandit/);
  assert.match(readme, /Web Worker/);
});

test("import works in Node ESM without any init call", () => {
  assert.equal(api.version(), packInfo.version);
  assert.deepEqual(api.gridInfo().arm_count, 1764);
  const g = api.armToGrasp(882);
  assert.deepEqual([g.ix, g.iy, g.orientation, g.x_m, g.y_m], [10, 10, 2, 0, 0]);
  assert.equal(api.graspToArm(g.ix, g.iy, g.orientation), 882);
});

test("the object listing keeps the unit in every field name", () => {
  const mug = api.objects().find((o) => o.id === "mug");
  assert.ok(mug.mass_kg > 0 && mug.mass === undefined);
  assert.equal(mug.size_m.length, 3);
});

test("bad input throws a JS Error with a clear message, and the module keeps working", () => {
  for (const [call, message] of [
    [() => api.armToGrasp(-1), /arm must be a whole number/],
    [() => api.armToGrasp(1764), /^arm must be a whole number from 0 to 1763, got 1764$/],
    [() => api.armToGrasp(Number.NaN), /arm must be a whole number/],
    [() => api.graspToArm(0, 21, 0), /^iy must be a whole number from 0 to 20, got 21$/],
    [() => api.graspToArm(0, 0, 2.5), /orientation must be a whole number/],
  ]) {
    assert.throws(call, (e) => e instanceof Error && message.test(e.message));
  }
  assert.equal(api.graspToArm(0, 0, 1), 1);
});

test("the TypeScript declarations of the API are real types, not any", () => {
  const dts = readFileSync(join(pkgDir, "grasp_bandit.d.ts"), "utf8");
  // Our part of the declarations ends where wasm-bindgen's init helpers begin.
  const ours = dts.split("export type InitInput")[0];
  assert.match(ours, /export interface ArmGrasp \{/);
  assert.match(ours, /export function armToGrasp\(arm: number\): ArmGrasp;/);
  assert.match(ours, /export function runStudy\(config\?: PartialConfig<StudyConfig>/);
  assert.deepEqual(ours.split("\n").filter((line) => /\bany\b/.test(line)), [], "no `any` in the API's types");
});

test("tsc accepts a consumer's code with partial configs and BigInt seeds, and catches its mistakes", () => {
  // @ts-expect-error lines must be errors: if the declarations stopped catching them, tsc fails.
  const consumer = `
import init, { BanditSession, LearningSession, evaluateObject, policyTable, replay, runStudy, scan } from "grasp-bandit";
import type { StudyReport } from "grasp-bandit";

const api = await init();
const report: StudyReport = runStudy({ runs: 500, seed: 1 }, (done: number, total: number) => void (done / total));
const seed: number | bigint = report.seed;
evaluateObject({ object: "mug", seed: 1, params: { k: 0.8 } });
const session = new LearningSession({ object: "ruler", trial: { grip_force_n: 5 }, perception: { parzen: { grid: { cells: 211 } } } });
session.step()?.record.success;
const bandit = new BanditSession("pcb", undefined, [0.5, 0.4], 2n ** 60n);
const arm: number | undefined = bandit.nextArm();
if (arm !== undefined) bandit.observe(arm, true);
policyTable({ k: 0.8 });
policyTable();
replay({ prior: [0.5], outcomes: [[1]] });
scan("ruler", 1).bestArm();
api.objectSpec("mug").parts.length;
// @ts-expect-error an unknown field
runStudy({ rusn: 500 });
// @ts-expect-error the algorithm is one of the names
new BanditSession("greedy", undefined, [0.5]);
// @ts-expect-error replay needs its outcomes
replay({ prior: [0.5] });
// @ts-expect-error a wrong type in a nested field
evaluateObject({ params: { k: "0.8" } });
void seed;
`;
  writeFileSync(join(project, "consumer.ts"), consumer);
  // The package's own .d.ts files are checked too (no skipLibCheck); no @types packages are needed.
  const compilerOptions = { noEmit: true, strict: true, target: "es2022", module: "nodenext", moduleResolution: "nodenext",
    lib: ["es2022", "dom"], types: [] };
  writeFileSync(join(project, "tsconfig.json"), JSON.stringify({ compilerOptions, files: ["consumer.ts"] }));
  const tsc = join(repoRoot, "tests", "js", "node_modules", "typescript", "bin", "tsc");
  try {
    execFileSync(process.execPath, [tsc, "--project", project], { cwd: project, encoding: "utf8" });
  } catch (e) {
    assert.fail(`tsc found errors:\n${e.stdout}${e.stderr}`);
  }
});
