// What a page does with grasp-bandit: the one import of the package README, a few calls on the main thread,
// the heavy call in a Web Worker. The results land in window.result for the test (tests/js/bundler.test.mjs).
import init, { BanditSession, gridInfo, runStudy, version } from "grasp-bandit";

const out = document.getElementById("out");
try {
  const api = await init(); // resolves at once: the module is ready when the import resolves
  const result = { version: version(), sameApi: api.version === version, arms: gridInfo().arm_count };

  const session = new BanditSession("pcb", { max_tries: 10 }, [0.9, 0.2]);
  const arm = session.nextArm();
  session.observe(arm, true);
  result.pulls = session.pulls;
  session.free();
  try {
    session.nextArm();
  } catch (e) {
    result.afterFree = e.message;
  }

  const config = { runs: 20, seed: 3 };
  result.mainStudy = runStudy(config).results.map((r) => r.mean_pulls);
  // The heavy call in a module worker, as the README shows: the page stays responsive meanwhile. A worker
  // has no import map, so without a bundler plain.html names one that imports the package by its path.
  const worker = window.WORKER_WITHOUT_BUNDLER
    ? new Worker(window.WORKER_WITHOUT_BUNDLER, { type: "module" })
    : new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
  result.workerStudy = await new Promise((resolve, reject) => {
    const progress = [];
    worker.onmessage = ({ data }) => {
      if (data.progress) progress.push(data.progress);
      else if (data.error) reject(new Error(data.error));
      else resolve({ means: data.report.results.map((r) => r.mean_pulls), lastProgress: progress.at(-1) });
    };
    worker.onerror = (e) => reject(new Error(`worker: ${e.message}`));
    worker.postMessage(config);
  });
  worker.terminate();
  window.result = result;
  out.textContent = JSON.stringify(result, null, 2);
} catch (e) {
  window.result = { error: String(e?.message ?? e) };
  out.textContent = `error: ${window.result.error}`;
}
