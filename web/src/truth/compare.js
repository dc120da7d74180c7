// The algorithm comparison on the oracle bandit from the core's report (`oracleBandit`, the CLI's
// `oracle-bandit --json` shape): per algorithm, the true success rate of the learned grasp against the
// training picks, both as means over the objects with their 95 % intervals as bars, beside two reference
// lines: the prior's grasp without learning, and the best grasp of every map.

import { chart } from '../ui/chart.js';
import { ALGORITHM_COLOURS } from '../ui/palette.js';

/**
 * Draws the comparison of `report` (null: a placeholder) on `canvas`, algorithms named by `names` (id ->
 * name); returns the number of points drawn (two per reference line, one per algorithm).
 */
export function renderComparison(canvas, report, names = {}) {
  const algorithms = report?.algorithms ?? [];
  const maxX = Math.max(10, ...algorithms.map((a) => a.training_picks.mean + a.training_picks.half_width));
  const x = [0, Math.ceil((maxX + 2) / 10) * 10];
  const level = (name, y, colour) => ({ name, colour, dash: [5, 4], width: 1.5, dots: false, points: [[x[0], y], [x[1], y]] });
  return chart(canvas, {
    x,
    y: [0, 1],
    xLabel: 'training picks (mean over objects)',
    yLabel: 'true success rate of the learned grasp',
    placeholder: 'Run the comparison to draw it',
    lines: report ? [level('prior only', report.prior_rate, '#999'), level('best arm', report.best_rate, '#444')] : [],
    marks: algorithms.map((a) => ({
      name: names[a.algorithm] ?? a.algorithm,
      colour: ALGORITHM_COLOURS[a.algorithm] || '#333',
      points: [{ x: a.training_picks.mean, y: a.learned_rate.mean, xErr: a.training_picks.half_width, yErr: a.learned_rate.half_width }],
    })),
  });
}
