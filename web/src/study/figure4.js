// Figure 4 of the paper from the core's study document ({results: [...]}, the CLI's `study --json` shape):
// Thompson and Uniform as curves of simple regret against their budget, PCB / OCB / OCB-tight / HDoC as
// points (mean pulls, mean regret) with the 95 % interval of the pulls as a horizontal bar.

import { chart } from '../ui/chart.js';

import { ALGORITHM_COLOURS } from '../ui/palette.js';

const SHAPES = { 0: 'circle', 1: 'square', 5: 'triangle' };

/** Draws Figure 4 of study document `doc` on `canvas`; returns the number of points drawn. */
export function renderStudy(canvas, doc) {
  const results = doc.results || [];
  const curves = new Map();
  const marks = new Map();
  let maxX = 10, maxY = 0.1;
  for (const r of results) {
    const x = r.mean_pulls, y = r.mean_regret;
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    maxX = Math.max(maxX, x + (r.pulls_ci95 || 0));
    maxY = Math.max(maxY, y);
    const colour = ALGORITHM_COLOURS[r.algorithm] || '#333';
    if (r.prior_quality == null) {
      if (!curves.has(r.algorithm)) curves.set(r.algorithm, { name: r.algorithm, colour, points: [] });
      curves.get(r.algorithm).points.push([x, y]);
    } else {
      const key = `${r.algorithm} e=${r.prior_quality}`;
      // OCB is drawn hollow: it often lands on PCB, which stays visible inside it.
      if (!marks.has(key)) marks.set(key, { name: key, colour, shape: SHAPES[r.prior_quality] || 'diamond', hollow: r.algorithm.startsWith('ocb'), points: [] });
      marks.get(key).points.push({ x, y, xErr: r.pulls_ci95 || 0 });
    }
  }
  for (const c of curves.values()) c.points.sort((a, b) => a[0] - b[0]);
  return chart(canvas, {
    x: [0, Math.ceil((maxX + 3) / 10) * 10],
    y: [0, Math.ceil(maxY * 10 + 0.5) / 10],
    xLabel: 'pulls used',
    yLabel: 'simple regret',
    placeholder: 'Run the study to draw Figure 4',
    lines: [...curves.values()],
    // PCB last, on top.
    marks: [...marks.values()].sort((a, b) => Number(a.name.startsWith('pcb')) - Number(b.name.startsWith('pcb'))),
  });
}
