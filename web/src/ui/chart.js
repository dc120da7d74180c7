// A small canvas chart: axes with ticks, line series, point series with error bars, and a legend.
// Used for the successes/failures chart and for Figure 4 (simple regret against pulls).

import { fit } from './maps.js';

function niceTicks(lo, hi, n = 5, integer = false) {
  const span = hi - lo || 1;
  const step0 = integer ? Math.max(1, span / n) : span / n;
  const mag = 10 ** Math.floor(Math.log10(step0));
  const mults = integer && mag < 10 ? [1, 2, 5, 10] : [1, 2, 2.5, 5, 10];
  const step = mults.map((m) => m * mag).find((s) => s >= step0) || mag * 10;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(+v.toFixed(10));
  return out;
}

/**
 * chart(canvas, {x: [lo, hi], y: [lo, hi], xLabel, yLabel, lines: [{name, colour, points: [[x, y]], dash}],
 *                marks: [{name, colour, shape, points: [{x, y, xErr, yErr}]}]})
 * Returns the number of data points drawn (used by the end-to-end test).
 */
export function chart(canvas, spec) {
  const { ctx, w, h } = fit(canvas);
  ctx.clearRect(0, 0, w, h);
  const m = { l: 46, r: 10, t: 10, b: 36 };
  const legendItems = [...(spec.lines || []), ...(spec.marks || [])].filter((s) => s.name);
  const legendCols = Math.max(1, Math.floor((w - m.l) / 150));
  const legendRows = Math.ceil(legendItems.length / legendCols);
  m.b += legendRows * 15;
  const pw = w - m.l - m.r, ph = h - m.t - m.b;
  const [x0, x1] = spec.x, [y0, y1] = spec.y;
  const X = (x) => m.l + ((x - x0) / (x1 - x0)) * pw;
  const Y = (y) => m.t + ph - ((y - y0) / (y1 - y0)) * ph;

  ctx.font = '11px system-ui, sans-serif';
  ctx.strokeStyle = '#e4e4de';
  ctx.fillStyle = '#555';
  ctx.lineWidth = 1;
  ctx.textAlign = 'center';
  for (const t of niceTicks(x0, x1, Math.max(2, Math.floor(pw / 60)), spec.integerX)) {
    ctx.beginPath(); ctx.moveTo(X(t), m.t); ctx.lineTo(X(t), m.t + ph); ctx.stroke();
    ctx.fillText(String(t), X(t), m.t + ph + 13);
  }
  ctx.textAlign = 'right';
  for (const t of niceTicks(y0, y1, Math.max(2, Math.floor(ph / 40)), spec.integerY)) {
    ctx.beginPath(); ctx.moveTo(m.l, Y(t)); ctx.lineTo(m.l + pw, Y(t)); ctx.stroke();
    ctx.fillText(String(t), m.l - 4, Y(t) + 4);
  }
  ctx.strokeStyle = '#888';
  ctx.strokeRect(m.l + 0.5, m.t + 0.5, pw, ph);
  ctx.fillStyle = '#333';
  ctx.textAlign = 'center';
  if (spec.xLabel) ctx.fillText(spec.xLabel, m.l + pw / 2, m.t + ph + 27);
  if (spec.yLabel) {
    ctx.save(); ctx.translate(11, m.t + ph / 2); ctx.rotate(-Math.PI / 2); ctx.fillText(spec.yLabel, 0, 0); ctx.restore();
  }

  let drawn = 0;
  ctx.save();
  ctx.beginPath(); ctx.rect(m.l, m.t, pw, ph); ctx.clip();
  for (const s of spec.lines || []) {
    ctx.strokeStyle = s.colour;
    ctx.lineWidth = s.width || 2;
    ctx.setLineDash(s.dash || []);
    ctx.beginPath();
    s.points.forEach(([x, y], i) => (i ? ctx.lineTo(X(x), Y(y)) : ctx.moveTo(X(x), Y(y))));
    ctx.stroke();
    ctx.setLineDash([]);
    if (s.dots !== false) for (const [x, y] of s.points) { dot(ctx, X(x), Y(y), 2.5, s.colour, 'circle'); }
    drawn += s.points.length;
  }
  for (const s of spec.marks || []) {
    for (const p of s.points) {
      ctx.strokeStyle = s.colour;
      ctx.lineWidth = 1.2;
      if (p.xErr) { ctx.beginPath(); ctx.moveTo(X(p.x - p.xErr), Y(p.y)); ctx.lineTo(X(p.x + p.xErr), Y(p.y)); ctx.stroke(); }
      if (p.yErr) { ctx.beginPath(); ctx.moveTo(X(p.x), Y(p.y - p.yErr)); ctx.lineTo(X(p.x), Y(p.y + p.yErr)); ctx.stroke(); }
      dot(ctx, X(p.x), Y(p.y), s.hollow ? 6 : 5, s.colour, p.shape || s.shape || 'circle', s.hollow);
      drawn += 1;
    }
  }
  ctx.restore();
  if (!drawn && spec.placeholder) {
    ctx.fillStyle = '#888';
    ctx.textAlign = 'center';
    ctx.font = '13px system-ui, sans-serif';
    ctx.fillText(spec.placeholder, m.l + pw / 2, m.t + ph / 2);
  }

  legendItems.forEach((s, i) => {
    const lx = m.l + (i % legendCols) * 150, ly = h - (legendRows - Math.floor(i / legendCols)) * 15 + 6;
    if (s.points && s.points.length && Array.isArray(s.points[0])) {
      ctx.strokeStyle = s.colour; ctx.lineWidth = 2; ctx.setLineDash(s.dash || []);
      ctx.beginPath(); ctx.moveTo(lx, ly); ctx.lineTo(lx + 16, ly); ctx.stroke(); ctx.setLineDash([]);
    } else dot(ctx, lx + 8, ly, 4.5, s.colour, s.shape || 'circle', s.hollow);
    ctx.fillStyle = '#333'; ctx.textAlign = 'left';
    ctx.fillText(s.name, lx + 21, ly + 4);
  });
  canvas.dataset.points = String(drawn);
  return drawn;
}

function dot(ctx, x, y, r, colour, shape, hollow = false) {
  ctx.fillStyle = colour;
  ctx.strokeStyle = hollow ? colour : '#fff';
  ctx.lineWidth = hollow ? 1.8 : 1;
  ctx.beginPath();
  if (shape === 'square') ctx.rect(x - r, y - r, 2 * r, 2 * r);
  else if (shape === 'triangle') { ctx.moveTo(x, y - r * 1.15); ctx.lineTo(x + r, y + r * 0.8); ctx.lineTo(x - r, y + r * 0.8); ctx.closePath(); }
  else if (shape === 'diamond') { ctx.moveTo(x, y - r * 1.2); ctx.lineTo(x + r, y); ctx.lineTo(x, y + r * 1.2); ctx.lineTo(x - r, y); ctx.closePath(); }
  else ctx.arc(x, y, r, 0, Math.PI * 2);
  if (!hollow) ctx.fill();
  ctx.stroke();
}
