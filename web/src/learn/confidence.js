// The posterior panel: what decides one arm, as the core computed it (its ArmConfidence: the arm's
// Beta(S + 1, F + 1), the target k, P(mu > k) against the accept level and P(mu < k) against the reject
// level, the rule that fires, the algorithm's verdict and score, Thompson's draw). The density curve is
// drawn from the core's samples; every probability shown is the core's, none is computed here.

import { fit } from '../ui/maps.js';
import { SUCCESS, FAILURE, OKABE_ITO } from '../ui/palette.js';

const RULE_WORDS = {
  untried: 'untried: nothing is known yet',
  'failed-first': 'a failure and no success: rejected (the paper\'s robot gave up on such a grasp)',
  above: 'P(μ > k) is above the accept level: accepted',
  band: 'μ lies within ε of k with the accept level\'s confidence: accepted',
  below: 'P(μ < k) is above the reject level: rejected',
  undecided: 'neither level is reached: keep trying',
};

const ROLE_WORDS = { chosen: 'chosen on the map', latest: 'the pick just made', first: "the prior's favourite" };

const fmt = (v, d = 2) => (v == null ? '–' : Number.isFinite(v) ? v.toFixed(d) : '∞');

export class ConfidenceView {
  /** `grid`: the core's grid; `labels`: algorithm id -> name. The panel's elements are the page's. */
  constructor(grid, labels, doc = document) {
    const $ = (id) => doc.getElementById(id);
    this.grid = grid;
    this.labels = labels;
    this.el = { panel: $('confidence-panel'), title: $('confidence-title'), canvas: $('cv-confidence'), text: $('confidence-text'), follow: $('btn-follow') };
  }

  /**
   * Draws `c` (the core's ArmConfidence of the session's algorithm `algorithm`; null: nothing to show yet).
   * `role`: why this arm: `chosen` (clicked on the map), `latest` (the pick just made) or `first` (the
   * prior's favourite, before any pick). The panel's `data-*` attributes carry the core's numbers for the
   * e2e test.
   */
  draw(c, algorithm, role) {
    const { el } = this;
    el.follow.hidden = role !== 'chosen';
    if (!c) {
      el.title.textContent = '';
      el.text.replaceChildren('The arm being tried appears here after the first pick; click any arm of the map to see its case.');
      fit(el.canvas).ctx.clearRect(0, 0, el.canvas.width, el.canvas.height);
      return;
    }
    const { ix, iy, orientation } = this.grid.cell(c.arm);
    el.title.textContent = `arm ${c.arm}: cell (${ix}, ${iy}), ${this.grid.degrees(orientation)}° (${ROLE_WORDS[role]})`;
    Object.assign(el.panel.dataset, {
      arm: String(c.arm), pAbove: String(c.p_above), pBelow: String(c.p_below), verdict: c.verdict,
      rule: c.rule ?? '', score: String(c.score), alpha: String(c.alpha), beta: String(c.beta),
    });
    this.curve(c);
    el.text.replaceChildren(...this.lines(c, algorithm));
  }

  /** The density, k, and the two shaded masses (above k: solid green; below k: hatched vermillion). */
  curve(c) {
    const { ctx, w, h } = fit(this.el.canvas);
    ctx.clearRect(0, 0, w, h);
    const m = { l: 8, r: 8, t: 8, b: 22 };
    const pw = w - m.l - m.r, ph = h - m.t - m.b;
    const d = c.density;
    const top = Math.max(...d.filter(Number.isFinite), 1e-9);
    const X = (x) => m.l + x * pw;
    const Y = (y) => m.t + ph - (Math.min(y, top) / top) * ph * 0.95;
    const xs = d.map((_, i) => i / (d.length - 1));
    const area = (from, to) => {
      ctx.beginPath();
      ctx.moveTo(X(from), Y(0));
      xs.forEach((x, i) => { if (x >= from && x <= to) ctx.lineTo(X(x), Y(d[i])); });
      ctx.lineTo(X(to), Y(0));
      ctx.closePath();
    };
    area(c.k, 1);
    ctx.fillStyle = withAlpha(SUCCESS, 0.45);
    ctx.fill();
    area(0, c.k);
    ctx.fillStyle = hatch(ctx, FAILURE);
    ctx.fill();
    ctx.beginPath();
    xs.forEach((x, i) => (i ? ctx.lineTo(X(x), Y(d[i])) : ctx.moveTo(X(x), Y(d[i]))));
    ctx.strokeStyle = '#222';
    ctx.lineWidth = 1.5;
    ctx.stroke();
    // Axis, k, the mean and (Thompson) the draw.
    ctx.strokeStyle = '#888';
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(m.l, Y(0) + 0.5); ctx.lineTo(m.l + pw, Y(0) + 0.5); ctx.stroke();
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#333';
    ctx.textAlign = 'center';
    for (const t of [0, 0.5, 1]) ctx.fillText(String(t), X(t), h - 8);
    vline(ctx, X(c.k), m.t, Y(0), '#222', [4, 3]);
    ctx.fillText(`k = ${c.k}`, Math.min(Math.max(X(c.k), m.l + 20), m.l + pw - 20), m.t + 9);
    if (c.sampled_rate != null) {
      vline(ctx, X(c.sampled_rate), m.t, Y(0), OKABE_ITO.blue, []);
      ctx.fillStyle = OKABE_ITO.blue;
      ctx.fillText('draw', X(c.sampled_rate), h - 8 - 11);
    }
    this.el.canvas.dataset.points = String(d.length);
  }

  /** The numbers and what they decide, in words. */
  lines(c, algorithm) {
    const name = this.labels[algorithm] ?? algorithm;
    const p = (text, cls) => Object.assign(document.createElement('p'), { textContent: text, className: cls ?? '' });
    const out = [
      p(`S ${c.successes}, F ${c.failures}: the success rate μ has the posterior Beta(${c.alpha}, ${c.beta}), mean ${fmt(c.mean, 3)}; prior ${fmt(c.prior)}.`),
    ];
    if (c.accept_level != null) {
      out.push(gauge(`P(μ > k) = ${fmt(c.p_above, 3)}`, c.p_above, c.accept_level, `accept level ${fmt(c.accept_level, 3)}`, SUCCESS, 'above'));
      out.push(gauge(`P(μ < k) = ${fmt(c.p_below, 3)}`, c.p_below, c.reject_level, `reject level ${fmt(c.reject_level, 3)}`, FAILURE, 'below'));
      out.push(p(`${name}: ${RULE_WORDS[c.rule] ?? c.rule}.`, 'verdict'));
    } else {
      out.push(p(`P(μ > k) = ${fmt(c.p_above, 3)}, P(μ < k) = ${fmt(c.p_below, 3)}. ${name} does not judge an arm by these: ` +
        (c.sampled_rate != null ? `it drew μ = ${fmt(c.sampled_rate, 3)} for this arm at its last choice and pulls the highest draw.` : 'it stops on its budget or by bounds of its own.')));
      out.push(p(`${name}'s verdict: ${c.verdict}.`, 'verdict'));
    }
    out.push(p(`${name}'s score for this arm: ${fmt(c.score, 3)} (the arm with the best score is tried next).`, 'small'));
    return out;
  }
}

/** A bar of probability `value` with a tick at `level`, labelled; filled solid when the level is passed. */
function gauge(label, value, level, levelLabel, colour, kind) {
  const row = document.createElement('div');
  row.className = `gauge ${kind}`;
  const text = document.createElement('span');
  text.textContent = `${label} ${value > level ? '>' : '≤'} ${levelLabel}`;
  const bar = document.createElement('span');
  bar.className = 'bar';
  bar.setAttribute('role', 'meter');
  bar.setAttribute('aria-valuemin', '0');
  bar.setAttribute('aria-valuemax', '1');
  bar.setAttribute('aria-valuenow', String(value));
  bar.setAttribute('aria-label', label);
  const fill = document.createElement('i');
  fill.style.width = `${(100 * value).toFixed(1)}%`;
  fill.style.background = colour;
  if (value <= level) fill.classList.add('below-level');
  const tick = document.createElement('b');
  tick.style.left = `${(100 * level).toFixed(1)}%`;
  bar.append(fill, tick);
  row.append(text, bar);
  return row;
}

function vline(ctx, x, y0, y1, colour, dash) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1.5;
  ctx.setLineDash(dash);
  ctx.beginPath(); ctx.moveTo(x, y0); ctx.lineTo(x, y1); ctx.stroke();
  ctx.setLineDash([]);
}

function withAlpha(hex, a) {
  const n = parseInt(hex.slice(1), 16);
  return `rgba(${n >> 16}, ${(n >> 8) & 255}, ${n & 255}, ${a})`;
}

/** A diagonal hatch of `colour`: the mass below k is told from the mass above by its pattern too. */
function hatch(ctx, colour) {
  const tile = new OffscreenCanvas(8, 8);
  const t = tile.getContext('2d');
  t.fillStyle = withAlpha(colour, 0.15);
  t.fillRect(0, 0, 8, 8);
  t.strokeStyle = withAlpha(colour, 0.8);
  t.lineWidth = 1.5;
  t.beginPath(); t.moveTo(0, 8); t.lineTo(8, 0); t.stroke();
  return ctx.createPattern(tile, 'repeat');
}
