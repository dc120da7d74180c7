// End-to-end in headless Chromium (playwright-core with the system browser; it never downloads one):
// web/serve.mjs serves the demo and the package, and the package runs in the page.
import test from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { join } from "node:path";
import { launchChromium, repoRoot } from "./helpers.mjs";

/** Starts web/serve.mjs on a free port; resolves with its base URL and the child process. */
function startServer() {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [join(repoRoot, "web", "serve.mjs"), "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
    let out = "";
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve({ url: m[0], child });
    });
    child.on("exit", (code) => reject(new Error(`serve.mjs exited with ${code}`)));
  });
}

const server = await startServer();
const browser = await launchChromium();

test.after(async () => {
  await browser.close();
  server.child.kill();
});

test("the demo page loads without errors and the package runs in it", async () => {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  const response = await page.goto(server.url);
  assert.equal(response.status(), 200);
  const result = await page.evaluate(async () => {
    const gb = await import("/pkg/grasp_bandit.js");
    await gb.default();
    const session = new gb.BanditSession("pcb", gb.paperParams(), [0.9, 0.2], 0);
    const arm = session.nextArm();
    session.observe(arm, true);
    let thrown = null;
    try { gb.armToGrasp(-1); } catch (e) { thrown = e instanceof Error ? e.message : String(e); }
    const out = { arms: gb.gridInfo().arm_count, arm, pulls: session.pulls, thrown };
    session.free();
    return out;
  });
  assert.deepEqual(result, { arms: 1764, arm: 0, pulls: 1, thrown: "arm must be a whole number from 0 to 1763, got -1" });
  assert.deepEqual(errors, []);
  await page.close();
});

test("the server refuses paths outside web/ and pkg/", async () => {
  const res = await fetch(new URL("/pkg/../../Cargo.toml", server.url));
  assert.notEqual(res.status, 200);
  const wasm = await fetch(new URL("/pkg/grasp_bandit_bg.wasm", server.url));
  assert.equal(wasm.headers.get("content-type"), "application/wasm");
});
