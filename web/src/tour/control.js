// The tour's controller: a step is opened from its address (`#tour/ruler`), sets the learning view's
// object, algorithm, seed and parameters to the step's, and plays its scripted picks there; the step's bar
// says what the paper reports and what the simulator does, and after the run whether it still gives what
// the step says it gives (steps.js holds the steps). A what-if step sets the "what if" panel's settings too and,
// after its picks, runs the panel's batch at its arm.

import { STEPS, stepAt } from './steps.js';
import { training } from '../state.js';
import { $ } from '../ui/dom.js';

/** The controller over `app` ({state, surfaces, refresh, serial, learn, whatIf, showView}). */
export function createTour(app) {
  const { state, surfaces, refresh, serial } = app;
  const tour = state.tour;
  const index = () => STEPS.indexOf(tour.step);
  const drawBar = () => surfaces.tour?.bar(tour.step, index(), STEPS.length, tour.note);

  /** Opens the step the address names (or leaves the tour when it names none). */
  async function followAddress() {
    const step = stepAt(location.hash);
    if (step === tour.step) return;
    tour.step = step;
    if (!step) { drawBar(); refresh(); return; }
    app.showView('learn');
    await setUp(step);
    $('tour-bar').focus();
  }

  /** The learning view set to `step`: its object, algorithm, seed and the default parameters, a fresh session. */
  async function setUp(step) {
    tour.note = `Setting up: ${step.object}, seed ${step.seed}…`;
    drawBar();
    refresh();
    await serial(async () => {
      const d = state.core.defaults.session;
      $('algorithm').value = step.algorithm ?? d.algorithm;
      for (const el of document.querySelectorAll('#params-box [data-default]')) el.value = String(d.params[el.dataset.default]);
      $('seed').value = String(step.seed);
      // A what-if step changes the settings it names; every other step runs on the paper's.
      app.whatIf.set(step.whatIf?.values ?? {});
      await app.learn.chooseObject(state.objects.find((o) => o.id === step.object));
    });
    tour.note = `Ready: press "Play this step" to run ${step.picks === 'decision' ? 'the picks until the algorithm decides' : `${step.picks} picks`}.`;
    drawBar();
    refresh();
  }

  /** Whether the page's session is the step's, before any pick (the reader may have changed something since). */
  const fresh = (step, s) => s && !s.log.length && s.config.object === step.object && s.config.seed === step.seed &&
    s.config.algorithm === (step.algorithm ?? state.core.defaults.session.algorithm) &&
    Object.entries(state.core.defaults.session.params).every(([k, v]) => s.config.params[k] === v) &&
    sameWhatIf(step, s);

  /** Whether session `s` runs with step `step`'s what-if (none for the steps on the paper's settings). */
  function sameWhatIf(step, s) {
    const p = app.whatIf.patch();
    return JSON.stringify(state.whatIf.values) === JSON.stringify(step.whatIf?.values ?? {}) &&
      JSON.stringify([s.config.trial, s.config.object_override]) === JSON.stringify([p.trial, p.object_override]);
  }

  /** Plays the step's scripted picks (set up afresh first if need be), then says whether they gave what the step says. */
  async function play() {
    const step = tour.step;
    if (!step || tour.playing) return;
    tour.playing = true;
    if (!fresh(step, state.session)) await setUp(step);
    tour.note = 'Playing…';
    drawBar();
    refresh();
    if (step.picks === 'decision') await serial(() => app.learn.runToDecision());
    else for (let i = 0; i < step.picks && !state.session?.decision; i++) await serial(() => app.learn.pickOnce());
    // A what-if step's second run: the batch at its arm, the paper's settings beside the step's.
    if (step.whatIf && state.session) {
      const [ix, iy, orientation] = step.whatIf.cell;
      await serial(() => app.whatIf.compare(state.core.grid.arm(ix, iy, orientation)));
    }
    tour.playing = false;
    tour.note = verdict(step, state.session);
    app.demo.tourPlayed = (app.demo.tourPlayed ?? 0) + 1;
    drawBar();
    refresh();
  }

  /** What the run gave, against what the step expects of it. */
  function verdict(step, s) {
    if (!s) return 'The run could not start: the status line at the top says why.';
    const { picks, successes } = training(s);
    const got = s.decision ? `${s.decision.kind} arm ${s.decision.arm} after ${picks} picks (${successes} successes)` : `${picks} picks, ${successes} successes, no decision yet`;
    const e = step.expect;
    const b = state.whatIf.batch;
    const count = (c) => (c ? [c.successes, c.picks] : null);
    const batch = step.whatIf ? { paper: count(b?.paper), changed: count(b?.changed) } : null;
    const sameBatch = !e.batch || JSON.stringify(batch) === JSON.stringify(e.batch);
    const same = (!e.decision || e.decision === s.decision?.kind) && (!e.training || (e.training[0] === successes && e.training[1] === picks)) && sameBatch;
    const batchText = batch ? `; at arm ${b?.arm}: ${batch.paper?.join(' of ')} held with the paper's settings, ${batch.changed?.join(' of ')} with the step's` : '';
    return same ? `Done: ${got}${batchText}, as the step says.` :
      `Done: ${got}${batchText}. The step was written for ${e.decision ?? ''} after ${e.training?.[1]} picks` +
      `${e.batch ? ` and ${e.batch.paper.join(' of ')} against ${e.batch.changed.join(' of ')}` : ''}: the simulator has changed since.`;
  }

  const go = (i) => { location.hash = STEPS[i] ? `tour/${STEPS[i].id}` : ''; };

  function wire() {
    window.addEventListener('hashchange', followAddress);
    $('btn-tour-play').addEventListener('click', play);
    $('btn-tour-prev').addEventListener('click', () => go(index() - 1));
    $('btn-tour-next').addEventListener('click', () => go(index() + 1));
    $('btn-tour-close').addEventListener('click', () => { history.pushState(null, '', location.pathname + location.search); followAddress(); });
  }

  return { wire, followAddress, play, drawList: () => surfaces.tour?.list(STEPS) };
}
