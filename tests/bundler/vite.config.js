// What Vite needs for grasp-bandit (the package README says the same):
// - worker.format "es": a worker that imports the package is an ES module (the package's browser entry waits
//   for its .wasm with a top-level await); Vite's default worker format, "iife", cannot hold it and the
//   build fails;
// - optimizeDeps.exclude: Vite 7's dev server pre-bundles dependencies with esbuild into .vite/deps/, away
//   from the .wasm, and `new URL("grasp_bandit_bg.wasm", import.meta.url)` then fetches its index.html
//   (checked by hand with Vite 7.3.8). Vite 8, which this test runs, finds the .wasm without it; it is here
//   because the README recommends one config for both.
// The production build needs nothing else: it sees the glue's `new URL(..., import.meta.url)` and ships the
// .wasm as an asset. This file imports nothing, so it loads wherever Vite is installed.
export default {
  optimizeDeps: { exclude: ["grasp-bandit"] },
  worker: { format: "es" },
  logLevel: "warn",
};
