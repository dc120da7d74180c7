// The page's start-up: the worker pool, the 3D view and the views drawn from the core's grid, the controls
// filled from the core (defaults, algorithms, families, the what-if's settings), the controllers of the views
// (learn/, truth/, study/, tour/, table1/, whatif/: each folder's control.js) over the one state object (state.js), and the tabs.
// Nothing here decides anything about grasps or arms: the core does, in the workers.

import { createPool, poolSize, wideSize } from './pool/pool.js';
import { OP } from './pool/protocol.js';
import { Grid } from './ui/grid.js';
import { createState, controls } from './state.js';
import * as views from './ui/build.js';
import { outcomeText } from './learn/cards.js';
import { radioGroup, tabList } from './ui/a11y.js';
import { LearnView } from './learn/view.js';
import { OracleView } from './truth/view.js';
import { StudyView } from './study/view.js';
import { ConfidenceView } from './learn/confidence.js';
import { TourView } from './tour/view.js';
import { Table1View } from './table1/view.js';
import { WhatIfView } from './whatif/view.js';
import { createLearn } from './learn/control.js';
import { createTruth } from './truth/control.js';
import { createStudy } from './study/control.js';
import { createTour } from './tour/control.js';
import { createTable1 } from './table1/control.js';
import { createWhatIf } from './whatif/control.js';
import { $, queue, debounce } from './ui/dom.js';

const state = createState();
const pool = createPool(poolSize(), wideSize());
// Read by the end-to-end tests (tests/e2e/) and scripts/bench-demo.mjs: progress counters, the load timing,
// the animation's frame rate, the last check's Table 1 row, and the state itself.
const demo = (window.__demo = { ready: false, picks: 0, sessions: 0, workers: pool.size, state });

const buttons = {
  pick: $('btn-pick'), run: $('btn-run'), reset: $('btn-reset'), check: $('btn-check'), study: $('btn-study'),
  reveal: $('btn-reveal'), raceStart: $('btn-race-start'), raceStep: $('btn-race-step'), raceRun: $('btn-race-run'),
  compare: $('btn-compare'), tourPlay: $('btn-tour-play'),
  whatIfCompare: $('btn-whatif-compare'), whatIfReset: $('btn-whatif-reset'),
  table1Run: $('btn-t1-run'), table1Stop: $('btn-t1-stop'), table1Csv: $('btn-t1-csv'), table1Json: $('btn-t1-json'),
};

function setStatus(text, error = false) {
  $('status').textContent = text;
  $('status').classList.toggle('error', error);
}

/**
 * What every controller works with: the state, the workers, the drawing surfaces (made at start-up), and
 * `serial`: session actions run one after another, so a click that arrives while a scan or a pick is still
 * running waits for it instead of interleaving with it in the worker.
 */
const app = {
  state, pool, demo, buttons, setStatus, serial: queue(),
  surfaces: { scene: null, learn: null, oracle: null, study: null, confidence: null, tour: null, table1: null, whatif: null },
  /** Every control's enabled state and label, from the state: called after every change of it. */
  refresh: () => views.applyControls(buttons, controls(state)),
};
app.learn = createLearn(app);
app.truth = createTruth(app);
app.study = createStudy(app);
app.tour = createTour(app);
app.table1 = createTable1(app);
app.whatIf = createWhatIf(app);

/** The page cannot start: say why in words, with the command that fixes it (never a silent hang). */
function failToLoad(message) {
  state.loadError = message;
  setStatus(message, true);
  demo.loadError = message;
  document.body.dataset.loadError = '1';
}

async function start() {
  const t0 = performance.now();
  demo.timings = {};
  const mark = (name) => { demo.timings[name] = Math.round(performance.now()); };
  // Worker 0 fetches and compiles the wasm while this thread loads three.js (the largest module).
  let SceneView;
  try {
    ({ SceneView } = await import('./scene3d/view.js'));
  } catch (e) {
    failToLoad(`three.js, which draws the robot, could not be loaded (${e.message}). It is installed in ` +
      'web/node_modules: run `make demo` in the repository (or `npm ci` in web/) and reload.');
    return;
  }
  mark('modules');
  // Compiling the module takes a second or two; if it never answers, say so rather than wait in silence.
  const slow = setTimeout(() => setStatus('The WebAssembly core has not answered after 30 s. If this persists, ' +
    'open the browser console and rebuild the package with `make demo`.', true), 30000);
  let core;
  try {
    core = await pool.loaded;
  } catch (e) {
    failToLoad(e.message);
    return;
  } finally {
    clearTimeout(slow);
  }
  mark('wasm');
  const grid = new Grid(core.grid);
  state.core = { ...core, grid };
  const labels = Object.fromEntries(core.algorithms.map((a) => [a.id, a.label]));
  const { surfaces } = app;
  surfaces.scene = new SceneView($('view3d'), core.gripper);
  surfaces.scene.speed = Number($('speed').value);
  surfaces.scene.onDone = (trial) => { $('phase').textContent = outcomeText(trial); };
  surfaces.scene.setWorkspace(grid);
  surfaces.learn = new LearnView(grid);
  surfaces.oracle = new OracleView(grid, labels);
  surfaces.study = new StudyView();
  surfaces.confidence = new ConfidenceView(grid, labels);
  surfaces.tour = new TourView();
  surfaces.table1 = new Table1View();
  surfaces.whatif = new WhatIfView();
  views.showGrid(document, grid);
  views.showProtocol(document, core.protocol);
  views.showDefaults(document, core.defaults);
  views.showLegends(document);
  fillControls(core);
  demo.fps = () => surfaces.scene.measuredFps();
  demo.animating = () => !!surfaces.scene.animating;
  demo.softwareGl = !!surfaces.scene.software;
  demo.scene = () => surfaces.scene.drawn();
  demo.frameGaps = (trial) => surfaces.scene.frameGaps(trial);
  demo.armCellOrigin = (arm) => surfaces.learn.arms.cellOrigin(arm);
  demo.truthCellOrigin = (arm) => surfaces.learn.truthMap.cellOrigin(arm);
  $('version').textContent = `core ${core.version}`;
  state.objects = await pool.session(OP.catalog);
  $('object-grid').replaceChildren(...views.objectButtons(state.objects, (o) => app.serial(() => app.learn.chooseObject(o))));
  radioGroup($('object-grid'));
  app.table1.setup();
  app.whatIf.setup();
  mark('catalog');
  setStatus(`Core ${core.version} ready.`);
  app.refresh();
  // The list of oracle maps is fetched while the first object is scanned.
  const maps = app.truth.loadMapIndex();
  // A what-if address (`#what-if?object=...&mass_factor=3`) sets the first session's object, seed and settings.
  const whatIf = app.whatIf.fromAddress();
  const named = state.objects.find((o) => o.id === (whatIf?.object ?? core.defaults.session.object));
  const first = named || state.objects[0];
  await app.serial(() => app.learn.chooseObject(first));
  await maps;
  mark('firstScan');
  demo.tti_ms = performance.now() - t0;
  demo.ttiFromNavigation_ms = performance.now();
  demo.ready = true;
  document.body.dataset.ready = '1';
  app.tour.followAddress();
  // The what-if's batch once the page is interactive (choosing the object forgot the address's arm).
  if (whatIf) {
    state.whatIf.arm = Number.isInteger(whatIf.arm) ? whatIf.arm : null;
    app.serial(() => app.whatIf.compare());
  }
}

/** The controls at the core's defaults: algorithms, parameters, seeds, the study's and the comparison's. */
function fillControls(core) {
  const options = () => core.algorithms.map((a) => new Option(a.label, a.id));
  $('algorithm').replaceChildren(...options());
  $('algorithm').value = core.defaults.session.algorithm;
  views.showAlgorithm($('algorithm-about'), core.algorithms, $('algorithm').value);
  for (const el of document.querySelectorAll('#params-box [data-default]')) el.value = String(core.defaults.session.params[el.dataset.default]);
  $('seed').value = String(core.defaults.session.seed);
  // The race offers the same algorithms, starting with the comparison's first two.
  const [a, b] = core.oracle.algorithms;
  for (const [id, value] of [['race-a', a], ['race-b', b]]) {
    $(id).replaceChildren(...options());
    $(id).value = value;
  }
  $('cmp-runs').value = String(core.oracle.runs);
  $('oracle-seed').value = String(core.oracle.seed);
  app.surfaces.study.setup(core.defaults.study, core.families);
}

/** Shows view `name` (a tab's `data-view`) and draws it (hidden canvases have no size, so views draw when shown). */
export function showView(name) {
  for (const t of document.querySelectorAll('nav [role="tab"]')) {
    const on = t.dataset.view === name;
    t.setAttribute('aria-selected', String(on));
    t.tabIndex = on ? 0 : -1;
  }
  for (const v of document.querySelectorAll('section.view')) v.hidden = v.dataset.view !== name;
  if (name === 'learn') { app.surfaces.scene?.resize(); app.learn.redraw(); } else if (name === 'oracle') app.truth.drawOracle();
  else if (name === 'study') app.study.draw();
  else if (name === 'table1') app.table1.shown();
  else app.tour.drawList();
}
app.showView = showView;

tabList(document.querySelector('nav[role="tablist"]'), (tab) => showView(tab.dataset.view));
app.learn.wire();
app.truth.wire();
app.study.wire();
app.tour.wire();
app.table1.wire();
app.whatIf.wire();
window.addEventListener('resize', debounce(() => { app.learn.redraw(); app.study.draw(); app.truth.drawOracle(); }, 100));
start();
