// Page side of the worker protocol (see ../worker/worker.js): `call(op, args, onProgress)` returns a promise.

export function createClient() {
  const worker = new Worker(new URL('../worker/worker.js', import.meta.url), { type: 'module' });
  const pending = new Map();
  let next = 1;
  worker.onmessage = (ev) => {
    const { id, result, error, progress } = ev.data;
    const p = pending.get(id);
    if (!p) return;
    if (progress !== undefined) {
      if (p.onProgress) p.onProgress(progress);
      return;
    }
    pending.delete(id);
    if (error !== undefined) p.reject(new Error(error));
    else p.resolve(result);
  };
  worker.onerror = (ev) => {
    const err = new Error(ev.message || 'worker failed to start');
    for (const p of pending.values()) p.reject(err);
    pending.clear();
  };
  return {
    call(op, args, onProgress) {
      const id = next++;
      return new Promise((resolve, reject) => {
        pending.set(id, { resolve, reject, onProgress });
        worker.postMessage({ id, op, args });
      });
    },
  };
}
