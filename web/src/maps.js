// Canvas drawing of the 2D maps: perception stages, the arm-state map and the oracle (truth) map. Pure
// rendering of arrays the core returned; y (away from the robot) is drawn upwards, so the maps read like the
// 3D view from above.

import { armState } from './state.js';

const DPR = () => Math.min(window.devicePixelRatio || 1, 2);

/** Sizes a canvas's backing store to its CSS size times the pixel ratio; returns a 2D context in CSS px. */
export function fit(canvas) {
  const r = canvas.getBoundingClientRect();
  const w = Math.max(1, Math.round(r.width));
  const h = Math.max(1, Math.round(r.height || r.width));
  const d = DPR();
  if (canvas.width !== w * d || canvas.height !== h * d) {
    canvas.width = w * d;
    canvas.height = h * d;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(d, 0, 0, d, 0, 0);
  return { ctx, w, h };
}

/** Viridis-like ramp, t in [0, 1]. */
export function ramp(t) {
  const stops = [
    [68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37],
  ];
  t = Math.min(1, Math.max(0, t));
  const x = t * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  const a = stops[i], b = stops[i + 1];
  return [0, 1, 2].map((k) => Math.round(a[k] + (b[k] - a[k]) * f));
}

function range(data) {
  let min = Infinity, max = -Infinity;
  for (const v of data) if (Number.isFinite(v)) { if (v < min) min = v; if (v > max) max = v; }
  if (!Number.isFinite(min)) return [0, 1];
  if (max - min < 1e-12) max = min + 1e-12;
  return [min, max];
}

/**
 * A row-major `cols x rows` map (data[iy * cols + ix]) as an image, iy = 0 at the bottom. NaN cells are
 * hatched grey (unobserved), counted in the canvas's `data-unobserved`. Returns the value range used.
 */
export function heatmap(canvas, data, cols, rows, { min, max, title } = {}) {
  const { ctx, w, h } = fit(canvas);
  ctx.clearRect(0, 0, w, h);
  if (!data) return empty(ctx, w, h, 'not available');
  const [lo, hi] = min !== undefined ? [min, max] : range(data);
  const img = new ImageData(cols, rows);
  let unobserved = 0;
  for (let iy = 0; iy < rows; iy++) {
    for (let ix = 0; ix < cols; ix++) {
      const v = data[iy * cols + ix];
      const o = ((rows - 1 - iy) * cols + ix) * 4;
      if (Number.isFinite(v)) {
        const [r, g, b] = ramp((v - lo) / (hi - lo));
        img.data.set([r, g, b, 255], o);
      } else {
        unobserved += 1;
        const c = (ix + iy) % 2 ? 200 : 225;
        img.data.set([c, c, c, 255], o);
      }
    }
  }
  const side = Math.min(w, h - (title ? 16 : 0));
  drawImage(ctx, img, (w - side) / 2, h - side, side);
  if (title) label(ctx, title, w / 2, 11);
  canvas.dataset.unobserved = String(unobserved);
  return [lo, hi];
}

/** Draws `img` scaled to a `side` x `side` square at (x, y), cells kept sharp. */
function drawImage(ctx, img, x, y, side) {
  const off = new OffscreenCanvas(img.width, img.height);
  off.getContext('2d').putImageData(img, 0, 0);
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(off, x, y, side, side);
}

function empty(ctx, w, h, text) {
  ctx.fillStyle = '#f1f1ee';
  ctx.fillRect(0, 0, w, h);
  ctx.fillStyle = '#888';
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = 'center';
  const lines = text.split('\n');
  lines.forEach((line, i) => ctx.fillText(line, w / 2, h / 2 + (i - (lines.length - 1) / 2) * 15));
}

function label(ctx, text, x, y) {
  ctx.fillStyle = '#333';
  ctx.font = '11px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.fillText(text, x, y);
}

/**
 * The raster scan seen from above: each IR reading (`scan.readings`, [x, y, z, ...] metres) as a dot
 * coloured by its height; readings of the table (z <= 2 mm, e.g. rays through a transparent part) show as
 * hollow grey dots. The canvas's `data-readings` / `data-object-readings` count the dots drawn.
 * `halfWidth_m` is the workspace half side (the grid's).
 */
export function scanView(canvas, scan, halfWidth_m) {
  const { ctx, w, h } = fit(canvas);
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = '#fbfbf8';
  ctx.fillRect(0, 0, w, h);
  const side = Math.min(w, h);
  const ox = (w - side) / 2, oy = (h - side) / 2;
  const X = (x) => ox + ((x + halfWidth_m) / (2 * halfWidth_m)) * side;
  const Y = (y) => oy + side - ((y + halfWidth_m) / (2 * halfWidth_m)) * side;
  ctx.strokeStyle = '#ccc';
  ctx.strokeRect(ox + 0.5, oy + 0.5, side - 1, side - 1);
  const pts = scan.readings;
  let zmax = 0;
  for (let i = 2; i < pts.length; i += 3) if (Number.isFinite(pts[i]) && pts[i] > zmax) zmax = pts[i];
  const r = Math.max(1, side / 170);
  let onObject = 0;
  for (let i = 0; i < pts.length; i += 3) {
    const x = X(pts[i]), y = Y(pts[i + 1]), z = pts[i + 2];
    ctx.beginPath();
    ctx.arc(x, y, r, 0, Math.PI * 2);
    if (Number.isFinite(z) && z > 0.002) {
      onObject += 1;
      const [cr, cg, cb] = ramp(z / (zmax || 1));
      ctx.fillStyle = `rgb(${cr},${cg},${cb})`;
      ctx.fill();
    } else {
      ctx.strokeStyle = '#aaa';
      ctx.lineWidth = 0.6;
      ctx.stroke();
    }
  }
  canvas.dataset.readings = String(pts.length / 3);
  canvas.dataset.objectReadings = String(onObject);
}

/**
 * One image per orientation (grid.cells per side, iy = 0 at the bottom) with the colour `rgb(arm)` of every
 * arm, each where the core's mapping (grid.cell) puts it.
 */
function orientationImages(grid, rgb) {
  const n = grid.cells;
  const images = Array.from({ length: grid.orientations }, () => new ImageData(n, n));
  for (let arm = 0; arm < grid.armCount; arm++) {
    const { ix, iy, orientation } = grid.cell(arm);
    const [r, g, b] = rgb(arm);
    images[orientation].data.set([r, g, b, 255], ((n - 1 - iy) * n + ix) * 4);
  }
  return images;
}

/**
 * Where `count` square panels of `side` px go in `cols` columns, centred in width `w`: [x0, y0] of every
 * panel. Rows are `side + labelH + gap` apart (a label line above each panel); the first starts at `top`.
 */
function panelOrigins(count, cols, side, w, { gap, labelH, top }) {
  const left = (w - cols * side - (cols - 1) * gap) / 2;
  return Array.from({ length: count }, (_, i) => [
    left + (i % cols) * (side + gap),
    top + Math.floor(i / cols) * (side + labelH + gap),
  ]);
}

/** The prior maps, one per orientation, on one common [0, 1] scale, in a square layout. */
export function priorMaps(canvas, prior, grid) {
  const { ctx, w, h } = fit(canvas);
  ctx.clearRect(0, 0, w, h);
  if (!prior) return empty(ctx, w, h, 'not available');
  const cols = Math.ceil(Math.sqrt(grid.orientations));
  const rows = Math.ceil(grid.orientations / cols);
  const gap = 10, labelH = 12;
  const side = Math.floor(Math.min((w - gap * (cols - 1)) / cols, (h - rows * labelH - gap * (rows - 1)) / rows));
  const images = orientationImages(grid, (arm) => ramp(prior[arm]));
  panelOrigins(grid.orientations, cols, side, w, { gap, labelH, top: labelH }).forEach(([x0, y0], o) => {
    drawImage(ctx, images[o], x0, y0, side);
    label(ctx, `${grid.degrees(o)}°`, x0 + side / 2, y0 - 2);
    fingerGlyph(ctx, x0 + side - 9, y0 + 9, grid.closing_rad[o], 6);
  });
}

/** A little two-finger glyph: fingers close along the direction `closing_rad` (from +x, y drawn up). */
function fingerGlyph(ctx, cx, cy, closing_rad, r) {
  const dx = Math.cos(closing_rad) * r, dy = -Math.sin(closing_rad) * r;
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(cx - dx, cy - dy);
  ctx.lineTo(cx + dx, cy + dy);
  ctx.stroke();
}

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
    this.paint((arm) => (covered && !covered[arm] ? hatch(this.grid, arm) : armColour(armState(arm, arms), arms.mean[arm], prior[arm])), {
      marks: [[latest, '#111'], [decided?.arm, '#0a6']],
    });
    const counts = { untried: 0, trying: 0, rejected: 0, accepted: 0 };
    for (let arm = 0; arm < this.grid.armCount; arm++) counts[armState(arm, arms)] += 1;
    this.canvas.dataset.counts = JSON.stringify(counts);
  }

  /**
   * An oracle map (engine.js truthMap: `rates`, `covered` by arm id): each measured arm coloured by its true
   * success rate on the ramp (0 dark, 1 bright), the others hatched. `marks`: [[arm, colour], ...] outlined;
   * `dots`: arms marked with a small white dot (e.g. the arms a session tried). The canvas's `data-covered`
   * counts the measured arms.
   */
  drawTruth({ rates, covered }, { marks = [], dots = [] } = {}) {
    this.paint((arm) => (covered[arm] ? ramp(rates[arm]) : hatch(this.grid, arm)), { marks, dots });
    this.canvas.dataset.covered = String(covered.reduce((n, c) => n + c, 0));
  }

  /** Draws the panels with colour `rgb(arm)` of every arm, then the outlines and dots. */
  paint(rgb, { marks = [], dots = [] }) {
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
    for (const [arm, colour, width = 2] of marks) {
      if (arm == null) continue;
      const [x, y] = this.cellOrigin(arm);
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.strokeRect(x - width / 2, y - width / 2, cs + width, cs + width);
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

const STATE_HUES = { trying: 38, rejected: 4, accepted: 140 };

/** [r, g, b] of an arm in state `state` with posterior mean `mean` and prior `prior`. */
function armColour(state, mean, prior) {
  if (state === 'untried') {
    const l = Math.round(235 - 120 * prior);
    return [l, l, Math.min(255, l + 12)];
  }
  // Lightness tracks the posterior mean: a confident good arm is saturated, a poor one pale.
  return hslToRgb(STATE_HUES[state], 0.75, (78 - 40 * mean) / 100);
}

/** CSS's hsl() as [r, g, b] (hue in degrees, saturation and lightness in [0, 1]). */
function hslToRgb(hue, s, l) {
  const a = s * Math.min(l, 1 - l);
  const f = (n) => {
    const k = (n + hue / 30) % 12;
    return Math.round(255 * (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return [f(0), f(8), f(4)];
}
