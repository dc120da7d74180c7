// The learning view's controller: choosing an object, the session's picks and runs, Stop, the Prior vs
// Marginal check, the policy table and the posterior panel's arm. It changes the page's state (state.js)
// and asks the views to draw it; the core, in worker 0, decides everything about grasps and arms.

import { OP, LIVE_SESSION as LIVE } from '../pool/protocol.js';
import { learningState, recordPick, training } from '../state.js';
import * as views from '../ui/build.js';
import { policyRows } from './cards.js';
import { priorVsMarginal, checkRounds } from './check.js';
import { $, onNextFrame, onPointer } from '../ui/dom.js';

/** The controller over `app` ({state, pool, demo, surfaces, refresh, setStatus, serial, truth, whatIf}). */
export function createLearn(app) {
  const { state, pool, demo, surfaces, refresh, setStatus, serial } = app;
  const session = pool.session;

  const params = () => {
    const num = (id) => Number($(id).value);
    return { k: num('p-k'), accept: num('p-accept'), reject: num('p-reject'), epsilon: num('p-epsilon'), max_tries: num('p-max') };
  };
  /**
   * The core's SessionConfig for the chosen object and the controls' values, with the "what if" panel's
   * changed trial settings and object override (whatif/: only what is changed, the core's defaults for the rest).
   */
  const sessionConfig = () => ({
    object: state.object.id, algorithm: $('algorithm').value, params: params(), seed: Number($('seed').value), ...app.whatIf.patch(),
  });

  /**
   * Runs `fn` as the session's task `name` (state.task; the controls follow). A failure is said in the
   * status line after `failure`, or handled by `onError` where the task's own view says it.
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

  async function chooseObject(o) {
    // The arm under study of the "what if" panel is an arm of the object it was studied on.
    if (state.object?.id !== o.id) state.whatIf.arm = null;
    state.object = o;
    views.markChosen($('object-grid'), o.id);
    $('object-info').textContent = views.objectSummary(o);
    surfaces.scene.setObject(o);
    app.truth.objectChosen(o);
    refresh();
    await openSession();
  }

  /** Starts a new learning session (scan, prior, bandit) on the chosen object with the controls' values. */
  async function openSession() {
    drawPolicy();
    if (!state.object) return;
    const config = sessionConfig();
    $('object-info').textContent = views.objectSummary(state.object, config.object_override?.mass_factor ?? 1);
    setStatus(`Scanning ${state.object.name}…`);
    await sessionTask('scan', async () => {
      state.session = null;
      state.session = learningState(config, await session(OP.open, { key: LIVE, config }));
      surfaces.scene.clearPicks();
      surfaces.learn.session(state.session);
      app.truth.draw();
      drawConfidence();
      setStatus(`${state.object.name}: ${state.session.scan.readingCount} IR readings. Ready to pick.`);
      demo.sessions += 1;
    }, { failure: 'Could not start a session' });
  }

  const recordPoses = () => surfaces.scene.speed > 0;

  async function pickOnce() {
    if (!state.session || state.session.decision) return;
    await sessionTask('pick', async () => {
      const r = await session(OP.pick, { key: LIVE, recordPoses: recordPoses() });
      takePick(r);
      if (r.trial) surfaces.scene.show(r.trial, r.grasp);
    }, { failure: 'Pick failed' });
  }

  async function runToDecision() {
    if (!state.session || state.session.decision) return;
    await sessionTask('run', () => session(OP.runToDecision, { key: LIVE, recordPoses: recordPoses() }, (r) => {
      takePick(r);
      if (r.trial) surfaces.scene.follow(r.trial, r.grasp);
    }), { failure: 'Run failed' });
  }

  /** Stop reaches the worker while the run is still in the queue. */
  const stop = () => session(OP.stop, { key: LIVE });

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
      const keepsFirst = await session(OP.keepsFirstGrasp, { key: LIVE });
      const r = await priorVsMarginal(pool, { config: s.config, priorArm: s.scan.bestArm, decidedArm: s.decision.arm, picks: checkPicks, keepsFirst });
      s.check = { ...r, ms: performance.now() - t0 };
      // For the e2e test, which compares the page's Table 1 row with the core's evaluateObject.
      const { picks, successes } = training(s);
      demo.lastRow = { config: s.config, decision: s.decision, training: [successes, picks], prior: r.prior, marginal: r.marginal, workers: r.workers };
    }, { onError: (e) => { s.check = { error: e.message }; } });
    surfaces.learn.check(s);
  }

  /** Draws the core's policy table for the current parameters. */
  async function drawPolicy() {
    const el = $('policy-table');
    try {
      el.replaceChildren(...policyRows(await session(OP.policyTable, { params: params(), maxCount: state.core.defaults.policy.max_count })));
    } catch (e) {
      el.textContent = `policy: ${e.message}`;
    }
  }

  /**
   * The posterior panel: the arm chosen on the map (state.session.shown, pinned) or else the latest pick's,
   * as the core computed it with the pick (the first pick's arm before any).
   */
  function drawConfidence() {
    const s = state.session;
    const role = s?.shown ? 'chosen' : s?.latest != null ? 'latest' : 'first';
    surfaces.confidence.draw(s?.shown ?? s?.confidence ?? null, s?.config.algorithm, role);
  }

  /** Shows arm `arm` in the posterior panel, from the core (OP.armConfidence); null follows the picks again. */
  async function showArm(arm) {
    const s = state.session;
    if (!s) return;
    s.shown = arm == null ? null : await session(OP.armConfidence, { key: LIVE, arm });
    drawConfidence();
  }

  /** While picks arrive, the arm map, the truth map, the chart and the posterior are drawn once per frame at most. */
  const drawProgressSoon = onNextFrame(() => {
    if (state.session) surfaces.learn.progress(state.session);
    // A pinned arm's case changes when it is picked again.
    const s = state.session;
    if (s?.shown && s.latest === s.shown.arm) s.shown = s.confidence;
    drawConfidence();
    app.truth.draw();
  });

  /** The learning view's canvases again (their size may have changed). */
  function redraw() {
    if (!state.session) return;
    surfaces.learn.perception(state.session);
    drawProgressSoon();
  }

  function wire() {
    const b = app.buttons;
    b.pick.addEventListener('click', () => serial(pickOnce));
    // While a run goes on this button stops it.
    b.run.addEventListener('click', () => (state.task === 'run' ? stop() : serial(runToDecision)));
    b.reset.addEventListener('click', () => serial(openSession));
    b.check.addEventListener('click', () => serial(runCheck));
    $('speed').addEventListener('change', () => { surfaces.scene.speed = Number($('speed').value); });
    for (const id of ['algorithm', 'seed', 'p-k', 'p-accept', 'p-reject', 'p-epsilon', 'p-max']) {
      $(id).addEventListener('change', () => { if (state.task !== 'run') serial(openSession); });
    }
    $('algorithm').addEventListener('change', () => views.showAlgorithm($('algorithm-about'), state.core.algorithms, $('algorithm').value));
    onPointer($('cv-arms'), (x, y, ev) => {
      if (!state.session) return;
      const arm = surfaces.learn.hover(state.session, x, y);
      if (ev.type === 'pointerdown' && arm != null) showArm(arm);
    });
    $('btn-follow').addEventListener('click', () => showArm(null));
  }

  return { wire, chooseObject, openSession, pickOnce, runToDecision, stop, runCheck, redraw, showArm, sessionConfig };
}
