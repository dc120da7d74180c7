// DOM builders every view shares: table cells and rows, the `data-*` fillers of the page's text, the
// controls' state, the object radio buttons. Each takes plain data from the page's state (state.js) and
// returns elements or text, or fills one element; no state of their own, no worker calls. The learning
// view's cards are learn/cards.js; canvases are drawn by maps.js and chart.js.

import { STATE_COLOURS, MARKS } from './palette.js';
import { stateMarkSvg } from './armmap.js';

/** Seconds one pick takes on the real robot (the paper's figure, used for the explanatory text only). */
const REAL_PICK_S = 90;

/** A table cell (`td` or `th`) holding `text`. */
export function cell(text, tag = 'td') {
  const c = document.createElement(tag);
  c.textContent = String(text);
  return c;
}

/** A table row of `cells` (strings or numbers); `classes[i]` is the class of cell i. */
export function row(cells, { tag = 'td', classes = {} } = {}) {
  const tr = document.createElement('tr');
  cells.forEach((text, i) => {
    const c = cell(text, tag);
    if (classes[i]) c.className = classes[i];
    tr.append(c);
  });
  return tr;
}

/** Fills the page's `[data-protocol]` texts from the core's Table 1 constants (`protocolInfo()`: check_picks). */
export function showProtocol(root, protocol) {
  for (const el of root.querySelectorAll('[data-protocol]')) el.textContent = String(protocol[el.dataset.protocol]);
}

/** Fills the page's `[data-grid]` texts and limits from the core's grid, so no size is written in the HTML twice. */
export function showGrid(root, grid) {
  const values = {
    cells: grid.cells,
    orientations: grid.orientations,
    arms: grid.armCount,
    cell_cm: Math.round(grid.cellSize_m * 100),
    hours: Math.round((grid.armCount * REAL_PICK_S) / 3600),
  };
  for (const el of root.querySelectorAll('[data-grid]')) el.textContent = String(values[el.dataset.grid]);
  for (const el of root.querySelectorAll('[data-grid-max]')) el.max = String(values[el.dataset.gridMax]);
}

/**
 * Fills the page's `[data-default]` texts (outside the parameter fields) from the core's config defaults
 * (`configDefaults()`), by their path (`session.perception.scan.rate_hz`); `data-unit="mm"` shows metres in
 * millimetres.
 */
export function showDefaults(root, defaults) {
  for (const el of root.querySelectorAll('span[data-default]')) {
    const value = el.dataset.default.split('.').reduce((o, k) => o?.[k], defaults);
    el.textContent = el.dataset.unit === 'mm' ? String(Math.round(value * 1e4) / 10) : String(value);
  }
}

/** The arm-state legend (each state's colour and its mark) and the outline colours of the truth maps. */
export function showLegends(root) {
  const legend = root.getElementById('arm-legend');
  const item = (state, text) => {
    const span = document.createElement('span');
    span.innerHTML = stateMarkSvg(state);
    span.append(text);
    return span;
  };
  legend.replaceChildren(item('untried', 'untried (darker: higher prior)'), item('trying', 'trying (dot)'),
    item('rejected', 'rejected (cross)'), item('accepted', 'accepted (tick)'));
  for (const el of root.querySelectorAll('[data-mark]')) el.style.borderColor = MARKS[el.dataset.mark];
  for (const el of root.querySelectorAll('[data-state-colour]')) el.style.background = STATE_COLOURS[el.dataset.stateColour];
}

/** What algorithm `id` does, from the core's list (`algorithms()`), into `el`. */
export function showAlgorithm(el, algorithms, id) {
  el.textContent = algorithms.find((a) => a.id === id)?.summary ?? '';
}

/** Sets every control's `disabled` and label from `controls()` (state.js); `buttons` by the same names. */
export function applyControls(buttons, controls) {
  for (const [name, c] of Object.entries(controls)) {
    const b = buttons[name];
    b.disabled = c.disabled;
    if (c.label !== undefined) b.textContent = c.label;
  }
}

// ---------------------------------------------------------------- objects

/** One radio button per catalog object (the group is a11y.js `radioGroup`); `onChoose(object)` on click. */
export function objectButtons(objects, onChoose) {
  return objects.map((o) => {
    const b = document.createElement('button');
    b.textContent = o.name;
    b.dataset.id = o.id;
    b.setAttribute('role', 'radio');
    b.setAttribute('aria-checked', 'false');
    if (o.transparent_parts > 0) {
      b.classList.add('poor-ir');
      b.title = 'has parts the IR sensor cannot see';
    }
    b.addEventListener('click', () => onChoose(o));
    return b;
  });
}

/** Marks the button of object `id` chosen in `container`. */
export function markChosen(container, id) {
  for (const b of container.children) b.setAttribute('aria-checked', String(b.dataset.id === id));
}

/**
 * A line about a catalog object: mass, parts, material, what IR cannot see, and its description; with a
 * what-if's `massFactor` (not 1) the mass it is picked at, beside the catalog's.
 */
export function objectSummary(o, massFactor = 1) {
  const unseen = o.transparent_parts;
  const grams = (kg) => `${(kg * 1000).toFixed(0)} g`;
  const mass = massFactor === 1 ? grams(o.mass_kg) : `${grams(o.mass_kg * massFactor)} in the what-if (the catalog's ${grams(o.mass_kg)} × ${massFactor})`;
  return `${o.name}: ${mass}, ${o.parts} part${o.parts === 1 ? '' : 's'}` +
    (o.material ? `, ${o.material}` : '') + (unseen ? `, ${unseen} invisible to IR` : '') +
    (o.description ? `. ${o.description[0].toUpperCase()}${o.description.slice(1)}` : '');
}
