// The page: starts the worker pool and the 3D view, turns clicks into actions on the page's state
// (state.js), and draws that state. Nothing here decides anything about grasps or arms: the core does, in
// the workers; the page keeps what they answer and draws it.

import { createPool, poolSize } from './pool.js';
import { Grid } from './grid.js';
import { createState, learningState, recordPick, training, controls, hasMap, raceState, recordRaceStep, raceOver } from './state.js';
import * as views from './views.js';
import { LearnView } from './learnview.js';
import { OracleView } from './oracleview.js';
import { renderStudy } from './study.js';
import { priorVsMarginal, checkRounds } from './check.js';

const $ = (id) => document.getElementById(id);
/** The workers' key for the page's learning session. */
const LIVE = 'live';

const state = createState();
const pool = createPool(poolSize());
/** The race's worker: it keeps the race's sessions (worker 1, or worker 0 in a pool of one). */
const raceWorker = pool.at(1);
/**
 * The views that need the core's grid or three.js, made once at start-up: the 3D view, the learning view
 * and the oracle view (race and comparison).
 */
const surfaces = { scene: null, learn: null, oracle: null };
// Read by the end-to-end tests (tests/e2e/): progress counters, the load timing, the animation's frame rate,
// the last check's Table 1 row, and the state itself.
const demo = (window.__demo = { ready: false, picks: 0, sessions: 0, workers: pool.size, state });

const ui = {
  status: $('status'),
  objectGrid: $('object-grid'),
  objectInfo: $('object-info'),
  phase: $('phase'),
  buttons: {
    pick: $('btn-pick'), run: $('btn-run'), reset: $('btn-reset'), check: $('btn-check'), study: $('btn-study'),
    reveal: $('btn-reveal'), raceStart: $('btn-race-start'), raceStep: $('btn-race-step'), raceRun: $('btn-race-run'),
    compare: $('btn-compare'),
  },
};

/**
 * Algorithm id -> short name ("PCB" of "PCB (prior confidence bound)"), from the learning view's algorithm
 * list (the page's one list of them).
 */
const algorithmNames = () => Object.fromEntries([...$('algorithm').options].map((o) => [o.value, o.textContent.replace(/\s*\(.*\)$/, '')]));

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
  state.core = { version: core.version, grid, protocol: core.protocol, oracle: core.oracle };
  surfaces.learn = new LearnView(grid);
  surfaces.oracle = new OracleView(grid, algorithmNames());
  scene.setWorkspace(grid);
  views.showGrid(document, grid);
  views.showProtocol(document, core.protocol);
  // The race offers the learning view's algorithms; the comparison's runs and seed start at the core's defaults.
  for (const [id, value] of [['race-a', 'pcb'], ['race-b', 'neighbour-pcb']]) {
    $(id).replaceChildren(...[...$('algorithm').options].map((o) => new Option(o.textContent, o.value)));
    $(id).value = value;
  }
  $('cmp-runs').value = String(core.oracle.runs);
  $('oracle-seed').value = String(core.oracle.seed);
  demo.fps = () => scene.measuredFps();
  demo.animating = () => !!scene.animating;
  demo.softwareGl = !!scene.software;
  demo.armCellOrigin = (arm) => surfaces.learn.arms.cellOrigin(arm);
  demo.truthCellOrigin = (arm) => surfaces.learn.truthMap.cellOrigin(arm);
  $('version').textContent = `core ${core.version}`;
  state.objects = await pool.session('catalog');
  ui.objectGrid.replaceChildren(...views.objectButtons(state.objects, (o) => serial(() => chooseObject(o))));
  mark('catalog');
  setStatus(`Core ${core.version} ready.`);
  refresh();
  // The list of oracle maps is fetched while the first object is scanned.
  const maps = loadMapIndex();
  await serial(() => chooseObject(state.objects.find((o) => o.id === 'ruler') || state.objects[0]));
  await maps;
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
  if (hasMap(state, o.id)) $('race-object').value = o.id;
  refresh();
  await openSession();
  if (state.oracle.revealed) await fetchTruth(o.id);
  drawTruth();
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
    drawTruth();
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
    // The check is likely next: start a worker for each of its rounds now.
    pool.warm(checkRounds(s.scan.bestArm, r.decision.arm, false).length);
  }
  drawProgressSoon();
}

/** The Prior vs Marginal check of the decided session, over the worker pool (check.js). */
async function runCheck() {
  const s = state.session;
  if (s?.decision?.arm == null) return;
  const checkPicks = state.core.protocol.check_picks;
  s.check = { running: true, picks: checkPicks };
  surfaces.learn.check(s);
  const t0 = performance.now();
  await sessionTask('check', async () => {
    const keepsFirst = await pool.session('keepsFirstGrasp', { key: LIVE });
    const r = await priorVsMarginal(pool, { config: s.config, priorArm: s.scan.bestArm, decidedArm: s.decision.arm, picks: checkPicks, keepsFirst });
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

/** While picks arrive, the arm map, the truth map and the chart are drawn once per frame at most. */
const drawProgressSoon = onNextFrame(() => {
  if (state.session) surfaces.learn.progress(state.session);
  drawTruth();
});

// ---------------------------------------------------------------- the truth (oracle maps)

/** Asks the worker which objects have oracle maps; the truth panel, the race's objects and the notes follow. */
async function loadMapIndex() {
  try {
    state.oracle.index = await pool.session('oracleIndex');
  } catch (e) {
    state.oracle.error = e.message;
    state.oracle.index = [];
  }
  surfaces.oracle.maps(state.oracle, state.objects, state.object?.id);
  refresh();
  drawTruth();
}

/** The oracle map of `id` from the worker, once (state.oracle.maps). */
async function fetchTruth(id) {
  if (!hasMap(state, id) || state.oracle.maps[id]) return;
  try {
    state.oracle.maps[id] = await pool.session('truth', { object: id });
  } catch (e) {
    state.oracle.maps[id] = { error: e.message };
  }
}

async function toggleTruth() {
  state.oracle.revealed = !state.oracle.revealed;
  refresh();
  drawTruth();
  if (state.oracle.revealed && state.object) await fetchTruth(state.object.id);
  drawTruth();
}

const drawTruth = () => surfaces.learn?.truth(state.session, state.oracle, state.object, state.objects);

// ---------------------------------------------------------------- race on the oracle bandit

/** The oracle bandit config of the race and the comparison: the core's default with the page's seed. */
const oracleConfig = (extra) => ({ ...state.core.oracle, seed: Number($('oracle-seed').value), ...extra });

/** Opens a race with the controls' object, algorithms and run (the worker scans every map's object once). */
async function startRace() {
  const args = { config: oracleConfig({ algorithms: [$('race-a').value, $('race-b').value] }), object: $('race-object').value, run: Number($('race-run').value) };
  state.race = null;
  state.raceStatus = { opening: true, note: 'Scanning the objects with maps…' };
  refresh();
  try {
    drawOracle();
    await fetchTruth(args.object);
    const truth = state.oracle.maps[args.object];
    if (truth.error) throw new Error(truth.error);
    state.race = raceState(args, await raceWorker('raceOpen', args));
    state.raceStatus.note = views.raceNote(state.race, state.objects);
    demo.races = (demo.races ?? 0) + 1;
  } catch (e) {
    state.raceStatus.note = `Could not start the race: ${e.message}`;
  }
  state.raceStatus.opening = false;
  refresh();
  drawOracle();
}

/** One pull of each lane that has not decided. */
async function stepRace(race) {
  recordRaceStep(race, await raceWorker('raceStep'));
  drawOracleSoon();
}

async function raceTask(name, fn) {
  const race = state.race;
  race.task = name;
  refresh();
  try {
    await fn(race);
  } catch (e) {
    state.raceStatus.note = `Race failed: ${e.message}`;
  }
  race.task = null;
  refresh();
  drawOracleSoon();
}

/** Pulls until both lanes have decided (or Stop), at the pace the control sets. */
const runRace = () => raceTask('run', async (race) => {
  while (race.task === 'run' && state.race === race && !raceOver(race)) {
    await stepRace(race);
    const pause = Number($('race-pace').value);
    if (pause > 0) await new Promise((r) => setTimeout(r, pause));
  }
});

// ---------------------------------------------------------------- comparison on the oracle bandit

async function runCompare() {
  const config = oracleConfig({ runs: Number($('cmp-runs').value) });
  const cmp = state.compare;
  Object.assign(cmp, { running: true, progress: 0, note: 'Running…' });
  refresh();
  const t0 = performance.now();
  try {
    drawOracle();
    cmp.report = await pool.run('compare', { config }, ({ fraction, partial, partialRuns }) => {
      cmp.progress = fraction;
      if (partial) {
        cmp.report = partial;
        cmp.note = `First ${partialRuns} runs per object drawn; running…`;
        drawOracle();
      } else drawOracleStatus();
    });
    cmp.progress = 1;
    cmp.note = `${config.runs} runs per object in ${((performance.now() - t0) / 1000).toFixed(1)} s.`;
    demo.compared = (demo.compared ?? 0) + 1;
  } catch (e) {
    cmp.note = `Comparison failed: ${e.message}`;
  }
  cmp.running = false;
  refresh();
  drawOracle();
}

/** The oracle view's status lines (drawn even while the view is hidden: they are text only). */
const drawOracleStatus = () => surfaces.oracle?.status(state);

/** The oracle view: its status lines, and the race and the comparison if the view is shown (hidden canvases have no size). */
function drawOracle() {
  drawOracleStatus();
  if ($('view-oracle').hidden || !surfaces.oracle) return;
  if (state.race) surfaces.oracle.race(state.race, state.oracle.maps[state.race.object]);
  surfaces.oracle.compare(state.compare.report, state.objects);
}

const drawOracleSoon = onNextFrame(drawOracle);

// Hover with a mouse, tap on a phone.
function onArmPointer(ev) {
  if (!state.session) return;
  const r = ev.currentTarget.getBoundingClientRect();
  surfaces.learn.hover(state.session, ev.clientX - r.left, ev.clientY - r.top);
}

// ---------------------------------------------------------------- study view

/** The study's status line and progress bar. */
function drawStudyStatus() {
  $('st-info').textContent = state.study.note;
  $('st-progress').value = state.study.progress;
}

/** The study's status, and its chart and table if the view is shown. */
function drawStudy() {
  drawStudyStatus();
  if ($('view-study').hidden) return;
  renderStudy($('cv-study'), state.study.doc);
  $('st-table').querySelector('tbody').replaceChildren(...views.studyRows(state.study.doc));
}

async function runStudy() {
  const st = state.study;
  const args = { runs: Number($('st-runs').value), seed: Number($('st-seed').value), family: $('st-family').value };
  Object.assign(st, { running: true, progress: 0, note: 'Running…' });
  refresh();
  const t0 = performance.now();
  try {
    drawStudy();
    st.doc = await pool.run('study', args, ({ done, total, partial, partialRuns }) => {
      st.progress = total ? done / total : 0;
      if (partial) {
        st.doc = partial;
        st.note = `First ${partialRuns} runs drawn; running…`;
        drawStudy();
      } else drawStudyStatus();
    });
    st.progress = 1;
    st.note = `${args.runs} runs in ${((performance.now() - t0) / 1000).toFixed(1)} s.`;
  } catch (e) {
    st.note = `Study failed: ${e.message}`;
  }
  st.running = false;
  refresh();
  drawStudy();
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
    if (b.dataset.view === 'learn') { surfaces.scene?.resize(); redrawLearning(); } else if (b.dataset.view === 'oracle') drawOracle(); else drawStudy();
  });
}
ui.buttons.pick.addEventListener('click', () => serial(pickOnce));
// Stop must reach the worker while the run is still in the queue.
ui.buttons.run.addEventListener('click', () => (state.task === 'run' ? pool.session('stop', { key: LIVE }) : serial(runToDecision)));
ui.buttons.reset.addEventListener('click', () => serial(openSession));
ui.buttons.check.addEventListener('click', () => serial(runCheck));
ui.buttons.study.addEventListener('click', runStudy);
ui.buttons.reveal.addEventListener('click', toggleTruth);
ui.buttons.raceStart.addEventListener('click', startRace);
ui.buttons.raceStep.addEventListener('click', () => raceTask('step', stepRace));
// While the race runs this button stops it (between two pulls).
ui.buttons.raceRun.addEventListener('click', () => { if (state.race.task === 'run') state.race.task = 'stop'; else runRace(); });
ui.buttons.compare.addEventListener('click', runCompare);
$('speed').addEventListener('change', () => { if (surfaces.scene) surfaces.scene.speed = Number($('speed').value); });
for (const id of ['algorithm', 'seed', 'p-k', 'p-accept', 'p-reject', 'p-epsilon', 'p-max']) {
  $(id).addEventListener('change', () => { if (state.task !== 'run') serial(openSession); });
}
$('cv-arms').addEventListener('pointermove', onArmPointer);
$('cv-arms').addEventListener('pointerdown', onArmPointer);
for (const ev of ['pointermove', 'pointerdown']) {
  $('cv-truth').addEventListener(ev, (e) => {
    const r = e.currentTarget.getBoundingClientRect();
    surfaces.learn?.truthHover(state.session, state.object && state.oracle.maps[state.object.id], e.clientX - r.left, e.clientY - r.top);
  });
  $('cv-race-truth').addEventListener(ev, (e) => {
    const truth = state.race?.object && state.oracle.maps[state.race.object];
    if (!truth || truth.error) return;
    const r = e.currentTarget.getBoundingClientRect();
    surfaces.oracle.hover(truth, e.clientX - r.left, e.clientY - r.top);
  });
}
window.addEventListener('resize', debounce(() => { redrawLearning(); drawStudy(); drawOracle(); }, 100));

start();
