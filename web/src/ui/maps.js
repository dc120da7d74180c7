// Canvas drawing of the 2D maps: perception stages, the arm-state map and the oracle (truth) map. Pure
// rendering of arrays the core returned; y (away from the robot) is drawn upwards, so the maps read like the
// 3D view from above.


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
export function drawImage(ctx, img, x, y, side) {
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

export function label(ctx, text, x, y) {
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
export function orientationImages(grid, rgb) {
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
export function panelOrigins(count, cols, side, w, { gap, labelH, top }) {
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
