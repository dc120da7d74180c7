// The npm package in a browser, three ways, with the one import the package README shows: built by Vite
// (tests/bundler/, the .wasm shipped as an asset), served by Vite's dev server, and without a bundler (an
// import map); each page runs calls on the main thread and the study in a module Web Worker, in headless
// Chromium, and must give what Node gives.
import test from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawn } from "node:child_process";
import { cpSync, readdirSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { installPackage, launchChromium, repoRoot } from "./helpers.mjs";
import { freePort, serveFolder, waitFor } from "../e2e/server.mjs";

const fixture = join(repoRoot, "tests", "bundler");
const { api, project } = await installPackage();
for (const f of ["index.html", "plain.html", "main.js", "worker.js", "plain-worker.js", "study-worker.js", "vite.config.js"]) {
  cpSync(join(fixture, f), join(project, f));
}
// Vite from tests/bundler/node_modules (scripts/setup.sh --js installs it from the committed lockfile).
const vite = join(dirname(createRequire(join(fixture, "package.json")).resolve("vite/package.json")), "bin", "vite.js");

const browser = await launchChromium();
test.after(() => browser.close());

/** What the page computes, the errors it met and the .wasm responses it got. */
async function runPage(url) {
  const page = await browser.newPage();
  const errors = [];
  const wasm = [];
  page.on("pageerror", (e) => errors.push(`pageerror: ${e.message}`));
  page.on("console", (m) => m.type() === "error" && errors.push(`console: ${m.text()}`));
  page.on("response", (r) => {
    if (r.status() >= 400) errors.push(`HTTP ${r.status()}: ${r.url()}`);
    if (r.url().endsWith(".wasm")) wasm.push({ status: r.status(), type: r.headers()["content-type"] });
  });
  try {
    await page.goto(url);
    await page.waitForFunction(() => window.result, null, { timeout: 60000 });
    return { result: await page.evaluate(() => window.result), errors, wasm };
  } finally {
    await page.close();
  }
}

/** The page's results must be the package's in Node. */
function checkResult({ result, errors, wasm }) {
  assert.deepEqual(errors, []);
  assert.equal(result.error, undefined, result.error);
  assert.ok(wasm.length >= 1 && wasm.every((w) => w.status === 200), `the .wasm was found: ${JSON.stringify(wasm)}`);
  assert.equal(result.version, api.version());
  assert.equal(result.sameApi, true, "init() resolves to the API");
  assert.equal(result.arms, 1764);
  assert.equal(result.pulls, 1);
  assert.equal(result.afterFree, "this BanditSession was freed: nextArm() cannot be used after free() (create a new BanditSession)");
  const node = api.runStudy({ runs: 20, seed: 3 }).results.map((r) => r.mean_pulls);
  assert.deepEqual(result.mainStudy, node, "the main thread's study is Node's");
  assert.deepEqual(result.workerStudy.means, node, "the worker's study is Node's");
  assert.deepEqual(result.workerStudy.lastProgress, [20, 20]);
}

test("vite build: the page and its worker bundle the package, ship the .wasm, and run in Chromium", async () => {
  execFileSync(process.execPath, [vite, "build"], { cwd: project, stdio: ["ignore", "pipe", "inherit"] });
  const assets = readdirSync(join(project, "dist", "assets"));
  assert.ok(assets.some((f) => f.endsWith(".wasm")), `a .wasm asset in dist/assets: ${assets}`);
  const server = await serveFolder(join(project, "dist"));
  try {
    const run = await runPage(server.page);
    checkResult(run);
    assert.ok(run.wasm.every((w) => w.type === "application/wasm"));
  } finally {
    await server.stop();
  }
});

test("vite dev server: the package excluded from optimizeDeps finds its .wasm", async () => {
  const port = await freePort();
  const child = spawn(process.execPath, [vite, "--port", String(port), "--strictPort", "--host", "127.0.0.1"], {
    cwd: project,
    stdio: ["ignore", "pipe", "pipe"],
  });
  let log = "";
  child.stdout.on("data", (d) => (log += d));
  child.stderr.on("data", (d) => (log += d));
  try {
    const url = `http://127.0.0.1:${port}/`;
    await waitFor(url, 30000, () => child.exitCode === null).catch((e) => assert.fail(`${e.message}: ${log}`));
    checkResult(await runPage(url));
  } finally {
    child.kill();
  }
});

test("without a bundler: an import map names the browser entry, served as it is", async () => {
  const server = await serveFolder(project);
  try {
    checkResult(await runPage(`${server.url}/plain.html`));
  } finally {
    await server.stop();
  }
});
