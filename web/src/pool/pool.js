// A small pool of Web Workers (../worker/worker.js), each with its own instance of the wasm core, so work made of
// independent picks runs on several cores. Worker 0 starts at once and holds the page's learning session;
// the others start on first use (or on `warm()`), so a page that never needs them pays for one only.

import { createClient } from './client.js';

/** Most workers the page starts: each holds its own wasm instance (some MB) and the work splits only so far. */
const MAX_WORKERS = 4;

/** How many workers for a browser with `cores` cores: one core is left to the page (drawing, 3D view). */
export function poolSize(cores = navigator.hardwareConcurrency || 1) {
  return Math.max(1, Math.min(cores - 1, MAX_WORKERS));
}

/**
 * How many workers a long batch of independent tasks may use while the page only draws its results (Table 1's
 * objects): one per core, at most MAX_WORKERS, and never fewer than the pool's own size.
 */
export function wideSize(cores = navigator.hardwareConcurrency || 1, size = poolSize(cores)) {
  return Math.max(size, Math.min(cores, MAX_WORKERS));
}

/**
 * A pool of `size` workers (`wide` of them at most for a `map` asked to run wide). `loaded` resolves to
 * worker 0's answer to `load` ({version, grid}).
 */
export function createPool(size, wide = size) {
  const workers = [];
  const spawn = () => {
    const client = createClient();
    const w = { index: workers.length, client, ready: client.call('load'), busy: 0 };
    workers.push(w);
    return w;
  };
  const first = spawn();

  /** Calls `op` on worker `w` once it has loaded the core, counting it busy meanwhile. */
  async function call(w, op, args, onProgress) {
    w.busy += 1;
    try {
      await w.ready;
      return await w.client.call(op, args, onProgress);
    } finally {
      w.busy -= 1;
    }
  }

  /** `n` workers (at most `limit`), the least busy first (worker 0 first among equals: it holds the page's session). */
  function pick(n, limit = size) {
    while (workers.length < Math.min(n, limit)) spawn();
    return [...workers].sort((a, b) => a.busy - b.busy || a.index - b.index).slice(0, n);
  }

  /**
   * Calls to worker `i % size` (started if need be), for work that keeps its state in one worker: a session
   * opened there is stepped there.
   */
  function at(i) {
    while (workers.length <= i % size) spawn();
    const w = workers[i % size];
    return (op, args, onProgress) => call(w, op, args, onProgress);
  }

  return {
    size,
    loaded: first.ready,
    /** Calls to worker 0, the one that holds the page's learning session. */
    session: at(0),
    at,
    /** Starts workers (up to `n` in all) so that a `map` of `n` tasks finds them ready. */
    warm: (n = size) => { pick(n); },
    wide,
    /**
     * Runs `tasks` ([{op, args}]) over the pool: each free worker takes the next task, in order, until none is
     * left or `stopped()` says so (the tasks running then finish). `onResult(i, result, call)` is awaited
     * after each task, before its worker takes the next; `call(op, args)` asks that same worker (free at that
     * moment). With `wide`, up to the pool's `wide` workers take part. Resolves to {results (in task order,
     * holes where a stop left a task undone), workers (how many took part), stopped (whether tasks were
     * left)}. Rejects with the first error.
     */
    async map(tasks, { onResult, stopped = () => false, wide: asWide = false } = {}) {
      const limit = asWide ? wide : size;
      const lanes = pick(Math.min(limit, tasks.length), limit);
      const results = new Array(tasks.length);
      let next = 0;
      await Promise.all(lanes.map(async (w) => {
        while (next < tasks.length && !stopped()) {
          const i = next++;
          results[i] = await call(w, tasks[i].op, tasks[i].args);
          if (onResult) await onResult(i, results[i], (op, args) => call(w, op, args));
        }
      }));
      return { results, workers: lanes.length, stopped: next < tasks.length };
    },
    /** One long task on the least busy worker other than worker 0 where there is one (the study). */
    run(op, args, onProgress) {
      const w = size > 1 ? pick(2).find((x) => x !== first) : first;
      return call(w, op, args, onProgress);
    },
  };
}
