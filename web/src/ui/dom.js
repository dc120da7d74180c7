// Small helpers every controller uses: element look-up and the timing of redraws and actions.

/** The page's element of id `id`. */
export const $ = (id) => document.getElementById(id);

/** `serial(fn)` runs `fn` once everything queued before it has finished (a failure does not block the queue). */
export function queue() {
  let tail = Promise.resolve();
  return (fn) => {
    const run = tail.then(fn);
    tail = run.catch(() => {});
    return run;
  };
}

/** A function that runs `fn` at the next animation frame, once however often it is called before. */
export function onNextFrame(fn) {
  let queued = false;
  return () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => { queued = false; fn(); });
  };
}

/** A function that runs `fn` `ms` after the last of a burst of calls. */
export function debounce(fn, ms) {
  let timer = 0;
  return () => { clearTimeout(timer); timer = setTimeout(fn, ms); };
}

/** Calls `fn(x, y)` with the CSS pixel of a pointer event on `el` (a hover with a mouse, a tap on a phone). */
export function onPointer(el, fn) {
  const handler = (ev) => {
    const r = el.getBoundingClientRect();
    fn(ev.clientX - r.left, ev.clientY - r.top, ev);
  };
  el.addEventListener('pointermove', handler);
  el.addEventListener('pointerdown', handler);
}
