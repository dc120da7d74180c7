// The arm grid's canvases: the arm-state map of a learning session or a race lane and the oracle (truth)
// map, one panel per orientation, with each state's colour and mark and the hit test. Pure rendering of
// arrays the core returned.

import { armState } from '../state.js';
import { STATE_COLOURS, MARKS } from './palette.js';
import { fit, ramp, drawImage, label, orientationImages, panelOrigins } from './maps.js';

/**
 * A map of every arm: one panel of grid.cells x grid.cells per orientation, each arm where the core's mapping
 * (grid.cell) puts it. `draw` shows the arm states of a session, `drawTruth` an oracle map; both may outline
 * arms (`marks`) and dot them. `armAt(x, y)` is the hit test of the last drawing.
 */
export class ArmMap {
  constructor(canvas, grid) {
    this.canvas = canvas;
    this.grid = grid;
    this.layout = null;
  }

  /**
   * The arm-state map: untried arms are grey, darker for a higher prior; tried arms take the colour of their
   * state with a lightness that shows the posterior mean. The latest arm is outlined black, the decided one
   * green; arms outside `covered` (where given: the oracle map's arms, by arm id) are hatched, never searched.
   * `arms`: the core's per-arm state ({S, F, policy, mean}); `prior` by arm id. The canvas's `data-counts`
   * counts the arms in each state.
   */
  draw(arms, prior, { latest = null, decided = null, covered = null } = {}) {
    const counts = { untried: 0, trying: 0, rejected: 0, accepted: 0 };
    const glyphs = [];
    for (let arm = 0; arm < this.grid.armCount; arm++) {
      const state = armState(arm, arms);
      counts[state] += 1;
      if (state !== 'untried') glyphs.push([arm, state]);
    }
    this.paint((arm) => (covered && !covered[arm] ? hatch(this.grid, arm) : armColour(armState(arm, arms), arms.mean[arm], prior[arm])), {
      marks: [[latest, MARKS.latest], [decided?.arm, MARKS.learned, 3]],
      glyphs,
    });
    this.canvas.dataset.counts = JSON.stringify(counts);
  }

  /**
   * An oracle map (worker/engine.js truthMap: `rates`, `covered` by arm id): each measured arm coloured by its true
   * success rate on the ramp (0 dark, 1 bright), the others hatched. `marks`: [[arm, colour], ...] outlined;
   * `dots`: arms marked with a small white dot (e.g. the arms a session tried). The canvas's `data-covered`
   * counts the measured arms.
   */
  drawTruth({ rates, covered }, { marks = [], dots = [] } = {}) {
    this.paint((arm) => (covered[arm] ? ramp(rates[arm]) : hatch(this.grid, arm)), { marks, dots });
    this.canvas.dataset.covered = String(covered.reduce((n, c) => n + c, 0));
  }

  /**
   * Draws the panels with colour `rgb(arm)` of every arm, then the dots, each state's mark (`glyphs`:
   * [[arm, state]]) and the outlines (`marks`: [[arm, colour, width, dash]]).
   */
  paint(rgb, { marks = [], dots = [], glyphs = [] }) {
    const { canvas, grid } = this;
    // All panels in a row when there is room for cells of at least 7 px, else a square layout; the
    // height follows.
    const width = canvas.getBoundingClientRect().width;
    const gap = 10, labelH = 16;
    const inRow = width >= grid.orientations * (grid.cells * 7 + gap);
    const cols = inRow ? grid.orientations : Math.ceil(Math.sqrt(grid.orientations));
    const rows = Math.ceil(grid.orientations / cols);
    const side = Math.floor((width - gap * (cols - 1)) / cols);
    canvas.style.height = `${rows * (side + labelH) + (rows - 1) * gap}px`;
    const { ctx, w, h } = fit(canvas);
    ctx.clearRect(0, 0, w, h);
    const panel = Math.floor(Math.min((w - gap * (cols - 1)) / cols, (h - labelH * rows - gap * (rows - 1)) / rows));
    const cs = panel / grid.cells;
    const origins = panelOrigins(grid.orientations, cols, panel, w, { gap, labelH, top: 14 });
    const images = orientationImages(grid, rgb);
    origins.forEach(([x0, y0], o) => {
      drawImage(ctx, images[o], x0, y0, panel);
      label(ctx, `closing ${grid.degrees(o)}°`, x0 + panel / 2, y0 - 3);
      ctx.strokeStyle = '#999';
      ctx.lineWidth = 1;
      ctx.strokeRect(x0 - 0.5, y0 - 0.5, panel + 1, panel + 1);
    });
    this.layout = { origins, cs };
    for (const arm of dots) {
      const [x, y] = this.cellOrigin(arm);
      ctx.beginPath();
      ctx.arc(x + cs / 2, y + cs / 2, Math.max(1.2, cs / 5), 0, Math.PI * 2);
      ctx.fillStyle = '#fff';
      ctx.fill();
      ctx.strokeStyle = '#333';
      ctx.lineWidth = 0.7;
      ctx.stroke();
    }
    for (const [arm, state] of glyphs) {
      const [x, y] = this.cellOrigin(arm);
      stateMark(ctx, state, x, y, cs);
    }
    for (const [arm, colour, width = 2, dash = []] of marks) {
      if (arm == null) continue;
      const [x, y] = this.cellOrigin(arm);
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.setLineDash(dash);
      ctx.strokeRect(x - width / 2, y - width / 2, cs + width, cs + width);
      ctx.setLineDash([]);
    }
  }

  /** Top-left corner, in CSS px, of `arm`'s cell in the last drawing. */
  cellOrigin(arm) {
    const { ix, iy, orientation } = this.grid.cell(arm);
    const [x0, y0] = this.layout.origins[orientation];
    return [x0 + ix * this.layout.cs, y0 + (this.grid.cells - 1 - iy) * this.layout.cs];
  }

  /** The arm under CSS pixel (x, y) of the canvas, or null. */
  armAt(x, y) {
    if (!this.layout) return null;
    const { origins, cs } = this.layout;
    const n = this.grid.cells;
    for (let o = 0; o < origins.length; o++) {
      const [x0, y0] = origins[o];
      const ix = Math.floor((x - x0) / cs), row = Math.floor((y - y0) / cs);
      if (ix >= 0 && ix < n && row >= 0 && row < n) return this.grid.arm(ix, n - 1 - row, o);
    }
    return null;
  }
}

/** The grey checker of an arm no map measured (as the depth map's unobserved cells). */
function hatch(grid, arm) {
  const { ix, iy } = grid.cell(arm);
  const c = (ix + iy) % 2 ? 200 : 225;
  return [c, c, c];
}

/** [r, g, b] of an arm in state `state` with posterior mean `mean` and prior `prior`. */
function armColour(state, mean, prior) {
  if (state === 'untried') {
    const l = Math.round(235 - 120 * prior);
    return [l, l, Math.min(255, l + 12)];
  }
  // The state's Okabe-Ito colour, paler for a lower posterior mean (its mark tells the state without colour).
  const n = parseInt(STATE_COLOURS[state].slice(1), 16);
  const white = 0.55 * (1 - mean);
  return [n >> 16, (n >> 8) & 255, n & 255].map((c) => Math.round(c + (255 - c) * white));
}

/**
 * The mark of a tried arm's state in a cell of side `cs` at (x, y): a dot while trying, a cross once
 * rejected, a tick once accepted, in black with a white halo so it reads on any colour.
 */
function stateMark(ctx, state, x, y, cs) {
  const c = (f) => [x + f[0] * cs, y + f[1] * cs];
  ctx.lineCap = 'round';
  for (const [colour, width] of [['#fff', Math.max(2, cs / 4)], ['#000', Math.max(1, cs / 9)]]) {
    ctx.strokeStyle = colour;
    ctx.fillStyle = colour;
    ctx.lineWidth = width;
    ctx.beginPath();
    if (state === 'trying') {
      ctx.arc(x + cs / 2, y + cs / 2, Math.max(0.8, cs / 7) + (colour === '#fff' ? width / 3 : 0), 0, Math.PI * 2);
      ctx.fill();
      continue;
    }
    const lines = state === 'rejected' ? [[[0.25, 0.25], [0.75, 0.75]], [[0.75, 0.25], [0.25, 0.75]]] : [[[0.2, 0.55], [0.42, 0.76]], [[0.42, 0.76], [0.8, 0.26]]];
    for (const [a, b] of lines) { ctx.moveTo(...c(a)); ctx.lineTo(...c(b)); }
    ctx.stroke();
  }
  ctx.lineCap = 'butt';
}

/** The legend's swatch of a state: its colour and its mark, as an inline SVG. */
export function stateMarkSvg(state) {
  const fill = state === 'untried' ? '#a9a9b6' : STATE_COLOURS[state];
  const mark = {
    untried: '',
    trying: '<circle cx="6" cy="6" r="1.8" fill="#000" stroke="#fff" stroke-width="0.8"/>',
    rejected: '<path d="M3 3L9 9M9 3L3 9" stroke="#fff" stroke-width="2.6"/><path d="M3 3L9 9M9 3L3 9" stroke="#000" stroke-width="1.2"/>',
    accepted: '<path d="M2.4 6.6L5 9.1L9.6 3.1" fill="none" stroke="#fff" stroke-width="2.6"/><path d="M2.4 6.6L5 9.1L9.6 3.1" fill="none" stroke="#000" stroke-width="1.2"/>',
  }[state];
  return `<svg class="swatch" width="12" height="12" viewBox="0 0 12 12" aria-hidden="true"><rect width="12" height="12" rx="2" fill="${fill}"/>${mark}</svg>`;
}
