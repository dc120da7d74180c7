// The study view's controller: runs the paper's Section 4.1 simulation in a worker other than the page's
// session's, drawing Figure 4 as the partial reports arrive.

import { OP } from '../pool/protocol.js';

/** The controller over `app` ({state, pool, surfaces, refresh}). */
export function createStudy(app) {
  const { state, pool, surfaces, refresh } = app;
  const draw = () => surfaces.study.draw(state.study);

  async function run() {
    const st = state.study;
    const args = surfaces.study.request();
    Object.assign(st, { running: true, progress: 0, note: 'Running…' });
    refresh();
    const t0 = performance.now();
    try {
      draw();
      st.doc = await pool.run(OP.study, args, ({ done, total, partial, partialRuns }) => {
        st.progress = total ? done / total : 0;
        if (partial) {
          st.doc = partial;
          st.note = `First ${partialRuns} runs drawn; running…`;
          draw();
        } else surfaces.study.status(st);
      });
      st.progress = 1;
      st.note = `${args.runs} runs in ${((performance.now() - t0) / 1000).toFixed(1)} s.`;
    } catch (e) {
      st.note = `Study failed: ${e.message}`;
    }
    st.running = false;
    refresh();
    draw();
  }

  const wire = () => app.buttons.study.addEventListener('click', run);
  return { wire, draw, run };
}
