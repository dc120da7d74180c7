// The learning view: draws one learning session's state (state.js `learningState`) into the page's panels:
// the perception stages, the arm-state map, the truth map (the object's oracle map, once revealed), the
// training curve, the log, the result and the check. It reads the state it is given and keeps nothing but
// its drawing surfaces.

import * as cards from './cards.js';
import * as text from '../truth/text.js';
import { training, listed } from '../state.js';
import { heatmap, scanView, priorMaps } from '../ui/maps.js';
import { ArmMap } from '../ui/armmap.js';
import { chart } from '../ui/chart.js';
import { SUCCESS, FAILURE, MARKS } from '../ui/palette.js';

export class LearnView {
  /** `grid`: the core's grid (grid.js). The panels are the page's elements of these ids. */
  constructor(grid, doc = document) {
    const $ = (id) => doc.getElementById(id);
    this.grid = grid;
    this.el = {
      scan: $('cv-scan'), scanCount: $('scan-count'), parzen: $('cv-parzen'), model: $('cv-model'), prior: $('cv-prior'),
      curve: $('cv-picks'), log: $('log').querySelector('tbody'), summary: $('session-info'), hover: $('arm-hover'),
      resultPanel: $('result-panel'), resultCard: $('result-card'), checkCard: $('check-card'),
      truthBody: $('truth-body'), truthInfo: $('truth-info'), truthHover: $('truth-hover'),
    };
    this.arms = new ArmMap($('cv-arms'), grid);
    this.truthMap = new ArmMap($('cv-truth'), grid);
  }

  /** Everything of session `s` (a new session, or the view shown again). */
  session(s) {
    this.perception(s);
    this.progress(s);
    this.el.log.replaceChildren(...s.log.map(cards.logRow).reverse());
    this.el.summary.textContent = cards.sessionSummary(s, training(s));
    this.result(s);
    this.check(s);
  }

  /** The scan, the depth map, the model and the prior maps. */
  perception(s) {
    const { scan } = s, { grid, el } = this;
    scanView(el.scan, scan, grid.halfWidth_m);
    el.scanCount.textContent = `(${scan.readingCount} readings)`;
    heatmap(el.parzen, scan.depthMap, scan.depthMapCells, scan.depthMapCells);
    heatmap(el.model, scan.model, grid.cells, grid.cells);
    priorMaps(el.prior, scan.prior, grid);
  }

  /** What changes with every pick: the arm-state map and the training curve. */
  progress(s) {
    this.arms.draw(s.arms, s.scan.prior, { latest: s.latest, decided: s.decision });
    const c = s.curve;
    chart(this.el.curve, {
      x: [0, Math.max(5, c[c.length - 1][0])],
      y: [0, Math.max(3, ...c.map((x) => Math.max(x[1], x[2])))],
      xLabel: 'picks',
      yLabel: 'count',
      integerX: true,
      integerY: true,
      lines: [
        { name: 'successes', colour: SUCCESS, points: c.map((x) => [x[0], x[1]]) },
        { name: 'failures (dashed)', colour: FAILURE, dash: [5, 3], points: c.map((x) => [x[0], x[2]]) },
      ],
    });
  }

  /** Pick `r`, just taken into `s`: its log row and the summary line (the canvases follow in `progress`). */
  pick(s, r) {
    if (r.arm != null && r.trial) this.el.log.prepend(cards.logRow(r));
    this.el.summary.textContent = cards.sessionSummary(s, training(s));
  }

  /** The result panel, shown once the session has decided. */
  result(s) {
    this.el.resultPanel.hidden = !s.decision;
    if (s.decision) this.el.resultCard.replaceChildren(...cards.resultCard(s, training(s)));
  }

  /** The check card; `data-done` marks a finished check (read by the e2e test). */
  check(s) {
    this.el.checkCard.replaceChildren(...cards.checkCard(s.check));
    this.el.checkCard.dataset.done = s.check?.prior ? '1' : '';
  }

  /**
   * The truth panel of session `s` (null before the first scan) on catalog object `object`: the object's
   * oracle map once revealed (`oracle`: state.js `oracle`), with the prior's favourite arm outlined blue,
   * the latest arm black, the decided one green and every tried arm dotted; or why there is none. The
   * panel's `data-state` says which (`none`, `hidden`, `loading`, `shown`, `error`; read by the e2e test).
   */
  truth(s, oracle, object, objects) {
    const { el } = this;
    const truth = object && oracle.maps[object.id];
    const has = !!object && listed(oracle.index, object.id);
    const state = !has ? 'none' : !oracle.revealed ? 'hidden' : !truth ? 'loading' : truth.error ? 'error' : !s ? 'loading' : 'shown';
    el.truthBody.hidden = state !== 'shown';
    el.truthBody.parentElement.dataset.state = state;
    if (state === 'none') el.truthInfo.textContent = object ? text.noMapText(object, oracle, objects) : '';
    else if (state === 'hidden') el.truthInfo.textContent = 'Where does this object really get picked up? Guess from the prior and the picks, then reveal the true success rate of every grasp.';
    else if (state === 'loading') el.truthInfo.textContent = 'Loading the oracle map…';
    else if (state === 'error') el.truthInfo.textContent = `The oracle map could not be read: ${truth.error}`;
    if (state !== 'shown') return;
    const tried = [];
    for (let arm = 0; arm < this.grid.armCount; arm++) if (s.arms.S[arm] + s.arms.F[arm] > 0) tried.push(arm);
    this.truthMap.drawTruth(truth, {
      marks: [[s.scan.bestArm, MARKS.prior, 2, [3, 2]], [s.latest, MARKS.latest], [s.decision?.arm, MARKS.learned, 3]],
      dots: tried,
    });
    this.truthMap.canvas.dataset.learnedArm = s.decision ? String(s.decision.arm) : '';
    el.truthInfo.replaceChildren(...text.truthSummary(truth, s, this.grid));
  }

  /** Describes the arm under CSS pixel (x, y) of the truth map. */
  truthHover(s, truth, x, y) {
    const arm = this.truthMap.armAt(x, y);
    if (arm == null || !truth || truth.error) this.el.truthHover.innerHTML = '&nbsp;';
    else this.el.truthHover.textContent = text.truthArmDescription(arm, truth, s, this.grid);
  }

  /** Describes the arm under CSS pixel (x, y) of the arm-state map; returns that arm (null: none). */
  hover(s, x, y) {
    const arm = this.arms.armAt(x, y);
    if (arm == null) this.el.hover.innerHTML = '&nbsp;';
    else this.el.hover.textContent = cards.armDescription(arm, s, this.grid);
    return arm;
  }
}
