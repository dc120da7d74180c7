// Shared helpers of the JS tests: the packed npm package installed into a throw-away project, the native
// CLI, and exact comparison of results.
import { execFileSync, spawnSync } from "node:child_process";
import { mkdtempSync, writeFileSync, existsSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve, dirname } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
export const repoRoot = resolve(here, "..", "..");
export const pkgDir = process.env.GRASP_BANDIT_PKG ?? join(repoRoot, "pkg");

/**
 * `npm pack`s pkg/, installs the tarball into a fresh project and imports `grasp-bandit` from there, so
 * the test sees exactly what a user of the published package sees (exports map, files list, Node entry).
 * Returns { api, project, packInfo } and removes the project at exit.
 */
export async function installPackage() {
  if (!existsSync(join(pkgDir, "package.json"))) {
    throw new Error(`no package at ${pkgDir}: run scripts/build-pkg.sh first`);
  }
  const project = mkdtempSync(join(tmpdir(), "grasp-bandit-js-"));
  process.on("exit", () => rmSync(project, { recursive: true, force: true }));
  const packJson = execFileSync("npm", ["pack", "--json", "--pack-destination", project, pkgDir], {
    encoding: "utf8",
    stdio: ["ignore", "pipe", "inherit"],
  });
  const packInfo = JSON.parse(packJson)[0];
  writeFileSync(join(project, "package.json"), JSON.stringify({ name: "consumer", private: true, type: "module" }));
  execFileSync("npm", ["install", "--no-audit", "--no-fund", "--offline", join(project, packInfo.filename)], {
    cwd: project,
    stdio: ["ignore", "ignore", "inherit"],
  });
  // The import must resolve by package name from the consumer project, as in a user's code.
  const entry = join(project, "entry.mjs");
  writeFileSync(entry, 'export * from "grasp-bandit";\nexport { default } from "grasp-bandit";\n');
  const api = await import(pathToFileURL(entry).href);
  return { api, project, packInfo };
}

/** Path of the native CLI (built with --features cli), or null when it is not built. */
export function cliPath() {
  const path = process.env.GRASP_BANDIT_CLI;
  return path && existsSync(path) ? path : null;
}

/**
 * Runs the native CLI with `args` and parses its JSON output; throws with its stderr on failure. Returns the
 * document without its `produced_by` (docs/cli.md): the CLI's provenance, which the package's results do
 * not carry.
 */
export function cliJson(args, input) {
  const path = cliPath();
  if (!path) throw new Error("GRASP_BANDIT_CLI is not set to a built grasp-bandit binary");
  const run = spawnSync(path, args, { input, encoding: "utf8", maxBuffer: 1 << 28 });
  if (run.status !== 0) throw new Error(`grasp-bandit ${args.join(" ")} exited ${run.status}: ${run.stderr}`);
  const { produced_by, ...document } = JSON.parse(run.stdout);
  if (produced_by?.program !== "grasp-bandit") throw new Error(`grasp-bandit ${args.join(" ")}: no produced_by`);
  return document;
}

/**
 * Exact equality of JSON-like values. The one allowance: an f32 crosses to JS widened to f64
 * (0.009999999776482582) while serde_json prints it shortest (0.01); both are the same f32, so numbers are
 * equal when they are identical or round to the identical f32. Returns null or the path of the first
 * difference.
 */
export function firstDifference(a, b, path = "$") {
  if (typeof a === "number" && typeof b === "number") {
    return a === b || Math.fround(a) === Math.fround(b) || (Number.isNaN(a) && Number.isNaN(b)) ? null : `${path}: ${a} != ${b}`;
  }
  if (a === null || b === null || typeof a !== "object" || typeof b !== "object") {
    return Object.is(a, b) ? null : `${path}: ${JSON.stringify(a)} != ${JSON.stringify(b)}`;
  }
  if (Array.isArray(a) !== Array.isArray(b)) return `${path}: array vs object`;
  const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
  for (const k of keys) {
    // serde-wasm-bindgen leaves a None out (undefined); serde_json writes null.
    const va = a[k] === undefined ? null : a[k];
    const vb = b[k] === undefined ? null : b[k];
    const d = firstDifference(va, vb, `${path}.${k}`);
    if (d) return d;
  }
  return null;
}

/**
 * Headless Debian Chromium through playwright-core (never a downloaded browser), with the flags a closed
 * network needs (otherwise Chromium keeps trying hosts that are refused).
 */
export async function launchChromium() {
  const { chromium } = await import("playwright-core");
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync"],
  });
}

/** `skip` option for tests that need the native CLI: skipped when it is not built, but never under CI. */
export const skipWithoutCli = cliPath() || process.env.CI ? false : "native CLI not built (set GRASP_BANDIT_CLI)";
