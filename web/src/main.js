// The page: starts the worker pool and the 3D view, turns clicks into actions on the page's state
// (state.js), and draws that state. Nothing here decides anything about grasps or arms: the core does, in
// the workers; the page keeps what they answer and draws it.

import { createPool, poolSize } from './pool.js';
import { Grid } from './grid.js';
import { createState, learningState, recordPick, training, controls } from './state.js';
import * as views from './views.js';
import { LearnView } from './learnview.js';
import { renderStudy } from './study.js';
import { priorVsMarginal, checkArms } from './check.js';

const $ = (id) => document.getElementById(id);
/** Check picks per arm: Table 1's protocol. */
const CHECK_PICKS = 10;
/** The workers' key for the page's learning session. */
const LIVE = 'live';

const state = createState();
const pool = createPool(poolSize());
/** The views that need the core's grid or three.js, made once at start-up: the 3D view and the learning view. */
const surfaces = { scene: null, learn: null };
// Read by the end-to-end tests (tests/e2e/): progress counters, the load timing, the animation's frame rate,
// the last check's Table 1 row, and the state itself.
const demo = (window.__demo = { ready: false, picks: 0, sessions: 0, workers: pool.size, state });

const ui = {
  status: $('status'),
  objectGrid: $('object-grid'),
  objectInfo: $('object-info'),
  phase: $('phase'),
  buttons: { pick: $('btn-pick'), run: $('btn-run'), reset: $('btn-reset'), check: $('btn-check'), study: $('btn-study') },
};

/** Every control's enabled state and label, from the state: called after every change of it. */
const refresh = () => views.applyControls(ui.buttons, controls(state));

function setStatus(text, error = false) {
  ui.status.textContent = text;
  ui.status.classList.toggle('error', error);
}

function params() {
  const num = (id) => Number($(id).value);
  return { k: num('p-k'), accept: num('p-accept'), reject: num('p-reject'), epsilon: num('p-epsilon'), max_tries: num('p-max') };
}

/** The core's SessionConfig for the chosen object and the controls' values. */
function sessionConfig() {
  return { object: state.object.id, algorithm: $('algorithm').value, params: params(), seed: Number($('seed').value) };
}

/**
 * Session actions run one after another: a click that arrives while a scan or a pick is still running
 * waits for it instead of being dropped or interleaving with it in the worker.
 */
const serial = queue();

// ---------------------------------------------------------------- start-up

async function start() {
  const t0 = performance.now();
  demo.timings = {};
  const mark = (name) => { demo.timings[name] = Math.round(performance.now()); };
  // Worker 0 fetches and compiles the wasm while this thread loads three.js (the largest module).
  let SceneView;
  try {
    ({ SceneView } = await import('./scene3d.js'));
  } catch (e) {
    failToLoad(`three.js, which draws the robot, could not be loaded (${e.message}). It is installed in ` +
      'web/node_modules: run `make demo` in the repository (or `npm ci` in web/) and reload.');
    return;
  }
  const scene = (surfaces.scene = new SceneView($('view3d')));
  scene.speed = Number($('speed').value);
  // The record has poses over time, not stage names per frame: show the clock, then the trial's outcome.
  scene.onFrame = (phase, t) => { ui.phase.textContent = phase || `t = ${t.toFixed(2)} s`; };
  scene.onDone = (trial) => { ui.phase.textContent = views.outcomeText(trial); };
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
  state.core = { version: core.version, grid };
  surfaces.learn = new LearnView(grid);
  scene.setWorkspace(grid);
  views.showGrid(document, grid);
  demo.fps = () => scene.measuredFps();
  demo.animating = () => !!scene.animating;
  demo.softwareGl = !!scene.software;
  demo.armCellOrigin = (arm) => surfaces.learn.arms.cellOrigin(arm);
  $('version').textContent = `core ${core.version}`;
  state.objects = await pool.session('catalog');
  ui.objectGrid.replaceChildren(...views.objectButtons(state.objects, (o) => serial(() => chooseObject(o))));
  mark('catalog');
  setStatus(`Core ${core.version} ready.`);
  refresh();
  await serial(() => chooseObject(state.objects.find((o) => o.id === 'ruler') || state.objects[0]));
  mark('firstScan');
  demo.tti_ms = performance.now() - t0;
  demo.ttiFromNavigation_ms = performance.now();
  demo.ready = true;
  document.body.dataset.ready = '1';
}

/** The page cannot start: say why in words, with the command that fixes it (never a silent hang). */
function failToLoad(message) {
  state.loadError = message;
  setStatus(message, true);
  demo.loadError = message;
  document.body.dataset.loadError = '1';
}

// ---------------------------------------------------------------- learning session

async function chooseObject(o) {
  state.object = o;
  views.markChosen(ui.objectGrid, o.id);
  ui.objectInfo.textContent = views.objectSummary(o);
  surfaces.scene.setObject(o);
  await openSession();
}

/**
 * Runs `fn` as the session's task `name` (state.task; the controls follow). A failure is said in the status
 * line after `failure`, or handled by `onError` where the task's own view says it.
 */
async function sessionTask(name, fn, { failure, onError } = {}) {
  state.task = name;
  refresh();
  try {
    await fn();
  } catch (e) {
    if (onError) onError(e);
    else setStatus(`${failure}: ${e.message}`, true);
  }
  state.task = null;
  refresh();
}

/** Starts a new learning session (scan, prior, bandit) on the chosen object with the controls' values. */
async function openSession() {
  drawPolicy();
  if (!state.object) return;
  const config = sessionConfig();
  setStatus(`Scanning ${state.object.name}…`);
  await sessionTask('scan', async () => {
    state.session = null;
    state.session = learningState(config, await pool.session('open', { key: LIVE, config }));
    surfaces.scene.clearPicks();
    surfaces.learn.session(state.session);
    setStatus(`${state.object.name}: ${state.session.scan.readingCount} IR readings. Ready to pick.`);
    demo.sessions += 1;
  }, { failure: 'Could not start a session' });
}

const recordPoses = () => surfaces.scene.speed > 0;

async function pickOnce() {
  if (!state.session || state.session.decision) return;
  await sessionTask('pick', async () => {
    const r = await pool.session('pick', { key: LIVE, recordPoses: recordPoses() });
    takePick(r);
    if (r.trial) surfaces.scene.show(r.trial, r.grasp);
  }, { failure: 'Pick failed' });
}

async function runToDecision() {
  if (!state.session || state.session.decision) return;
  await sessionTask('run', () => pool.session('runToDecision', { key: LIVE, recordPoses: recordPoses() }, (r) => {
    takePick(r);
    if (r.trial) surfaces.scene.follow(r.trial, r.grasp);
  }), { failure: 'Run failed' });
}

/** Takes in one pick the worker made (a single pick or one of a run). */
function takePick(r) {
  const s = state.session;
  recordPick(s, r);
  if (r.arm != null && r.trial) demo.picks += 1;
  surfaces.learn.pick(s, r);
  if (r.decision) {
    surfaces.learn.result(s);
    setStatus(`${state.object.name}: decided after ${training(s).picks} picks (${r.decision.kind}, arm ${r.decision.arm}).`);
    // The check is likely next: start its workers now.
    pool.warm(checkArms(s.scan.bestArm, r.decision.arm).length);
  }
  drawProgressSoon();
}

/** The Prior vs Marginal check of the decided session, over the worker pool (check.js). */
async function runCheck() {
  const s = state.session;
  if (s?.decision?.arm == null) return;
  s.check = { running: true, picks: CHECK_PICKS };
  surfaces.learn.check(s);
  const t0 = performance.now();
  await sessionTask('check', async () => {
    const r = await priorVsMarginal(pool, { config: s.config, priorArm: s.scan.bestArm, decidedArm: s.decision.arm, picks: CHECK_PICKS });
    s.check = { ...r, ms: performance.now() - t0 };
    // For the e2e test, which compares the page's Table 1 row with the core's evaluateObject.
    const { picks, successes } = training(s);
    demo.lastRow = { config: s.config, decision: s.decision, training: [successes, picks], prior: r.prior, marginal: r.marginal, workers: r.workers };
  }, { onError: (e) => { s.check = { error: e.message }; } });
  surfaces.learn.check(s);
}

// ---------------------------------------------------------------- drawing the learning view

/** Draws the core's policy table for the current parameters. */
async function drawPolicy() {
  const el = $('policy-table');
  try {
    el.replaceChildren(...views.policyRows(await pool.session('policyTable', { params: params(), maxCount: 8 })));
  } catch (e) {
    el.textContent = `policy: ${e.message}`;
  }
}

/** The learning view's canvases again (their size may have changed). */
function redrawLearning() {
  if (!state.session) return;
  surfaces.learn.perception(state.session);
  drawProgressSoon();
}

/** While picks arrive, the arm map and the chart are drawn once per frame at most. */
const drawProgressSoon = onNextFrame(() => { if (state.session) surfaces.learn.progress(state.session); });

// Hover with a mouse, tap on a phone.
function onArmPointer(ev) {
  if (!state.session) return;
  const r = ev.currentTarget.getBoundingClientRect();
  surfaces.learn.hover(state.session, ev.clientX - r.left, ev.clientY - r.top);
}

// ---------------------------------------------------------------- study view

function drawStudy() {
  if ($('view-study').hidden) return;
  renderStudy($('cv-study'), state.study.doc);
  $('st-table').querySelector('tbody').replaceChildren(...views.studyRows(state.study.doc));
}

async function runStudy() {
  state.study.running = true;
  refresh();
  const prog = $('st-progress');
  const args = { runs: Number($('st-runs').value), seed: Number($('st-seed').value), family: $('st-family').value };
  $('st-info').textContent = 'Running…';
  const t0 = performance.now();
  try {
    state.study.doc = await pool.run('study', args, ({ done, total, partial, partialRuns }) => {
      prog.value = total ? done / total : 0;
      if (partial) {
        state.study.doc = partial;
        drawStudy();
        $('st-info').textContent = `First ${partialRuns} runs drawn; running…`;
      }
    });
    prog.value = 1;
    drawStudy();
    $('st-info').textContent = `${args.runs} runs in ${((performance.now() - t0) / 1000).toFixed(1)} s.`;
  } catch (e) {
    $('st-info').textContent = `Study failed: ${e.message}`;
  }
  state.study.running = false;
  refresh();
}

// ---------------------------------------------------------------- wiring

/** `serial(fn)` runs `fn` once everything queued before it has finished. */
function queue() {
  let tail = Promise.resolve();
  return (fn) => {
    const run = tail.then(fn);
    tail = run.catch(() => {});
    return run;
  };
}

/** A function that runs `fn` at the next animation frame, once however often it is called before. */
function onNextFrame(fn) {
  let queued = false;
  return () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => { queued = false; fn(); });
  };
}

/** A function that runs `fn` `ms` after the last of a burst of calls. */
function debounce(fn, ms) {
  let timer = 0;
  return () => { clearTimeout(timer); timer = setTimeout(fn, ms); };
}

for (const b of document.querySelectorAll('nav button')) {
  b.addEventListener('click', () => {
    for (const x of document.querySelectorAll('nav button')) x.setAttribute('aria-selected', String(x === b));
    for (const v of document.querySelectorAll('section.view')) v.hidden = v.dataset.view !== b.dataset.view;
    if (b.dataset.view === 'learn') { surfaces.scene?.resize(); redrawLearning(); } else drawStudy();
  });
}
ui.buttons.pick.addEventListener('click', () => serial(pickOnce));
// Stop must reach the worker while the run is still in the queue.
ui.buttons.run.addEventListener('click', () => (state.task === 'run' ? pool.session('stop', { key: LIVE }) : serial(runToDecision)));
ui.buttons.reset.addEventListener('click', () => serial(openSession));
ui.buttons.check.addEventListener('click', () => serial(runCheck));
ui.buttons.study.addEventListener('click', runStudy);
$('speed').addEventListener('change', () => { if (surfaces.scene) surfaces.scene.speed = Number($('speed').value); });
for (const id of ['algorithm', 'seed', 'p-k', 'p-accept', 'p-reject', 'p-epsilon', 'p-max']) {
  $(id).addEventListener('change', () => { if (state.task !== 'run') serial(openSession); });
}
$('cv-arms').addEventListener('pointermove', onArmPointer);
$('cv-arms').addEventListener('pointerdown', onArmPointer);
window.addEventListener('resize', debounce(() => { redrawLearning(); drawStudy(); }, 100));

start();
