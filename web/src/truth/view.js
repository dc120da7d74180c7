// The oracle view: draws the race (state.js raceState: two lanes on the oracle bandit, each with its arm-state
// map, their training curves, the truth map with both learned grasps, the verdict) and the comparison (the
// core's oracle bandit report as a chart and a table). It reads the state it is given and keeps nothing but
// its drawing surfaces.

import * as text from './text.js';
import { raceOver, raceWinner, listed } from '../state.js';
import { ArmMap } from '../ui/armmap.js';
import { chart } from '../ui/chart.js';
import { renderComparison } from './compare.js';
import { ALGORITHM_COLOURS, MARKS } from '../ui/palette.js';

export class OracleView {
  /** `grid`: the core's grid (grid.js); `names`: algorithm id -> label. The panels are the page's elements. */
  constructor(grid, names, doc = document) {
    const $ = (id) => doc.getElementById(id);
    this.grid = grid;
    this.names = names;
    this.lanes = [0, 1].map((i) => ({ name: $(`lane${i}-name`), info: $(`lane${i}-info`), map: new ArmMap($(`cv-lane${i}`), grid) }));
    this.truthMap = new ArmMap($('cv-race-truth'), grid);
    this.el = {
      curve: $('cv-race-curve'), verdict: $('race-verdict'), info: $('race-info'), hover: $('race-hover'),
      compare: $('cv-compare'), table: $('cmp-table').querySelector('tbody'), compareInfo: $('cmp-info'),
      mapsNote: $('maps-note'), raceObject: $('race-object'), compareProgress: $('cmp-progress'), compareStatus: $('cmp-status'),
    };
  }

  /**
   * Which objects have maps (`oracle`: state.js `oracle`, `objects`: the catalog): the note under the view's
   * title and the race's object list, keeping the object chosen there if it is still listed, else `preferred`.
   */
  maps(oracle, objects, preferred) {
    this.el.mapsNote.textContent = oracle.error ? `The oracle maps could not be listed: ${oracle.error}` : text.mapsNote(oracle.index, objects);
    const select = this.el.raceObject;
    const chosen = select.value;
    select.replaceChildren(...text.mapOptions(oracle.index, objects));
    for (const id of [chosen, preferred]) if (listed(oracle.index, id)) { select.value = id; break; }
  }

  /** The race's and the comparison's status lines and the comparison's progress bar (state.js). */
  status({ raceStatus, compare }) {
    this.el.info.textContent = raceStatus.note;
    this.el.compareStatus.textContent = compare.note;
    this.el.compareProgress.value = compare.progress;
  }

  /**
   * Everything of race `race` with its object's truth map `truth` (the worker's `truth` answer). The
   * verdict's `data-done` marks a finished race (read by the e2e test).
   */
  race(race, truth) {
    race.lanes.forEach((lane, i) => {
      const v = this.lanes[i];
      v.name.textContent = this.names[lane.algorithm] ?? lane.algorithm;
      v.name.style.color = ALGORITHM_COLOURS[lane.algorithm] || '';
      v.info.textContent = text.laneSummary(lane);
      v.map.draw(lane.arms, race.prior, { latest: lane.latest, decided: lane.decision, covered: truth.covered });
    });
    const winner = raceWinner(race);
    // The winner's learned arm in green, the other's in orange, the prior's in blue; before the end, each
    // lane's latest arm.
    const marks = [[race.priorArm, MARKS.prior, 2, [3, 2]]];
    for (const lane of race.lanes) {
      const arm = lane.decision?.arm ?? lane.latest;
      if (arm != null) marks.push([arm, raceOver(race) && lane === winner ? MARKS.learned : MARKS.other, lane === winner ? 3 : 2]);
    }
    this.truthMap.drawTruth(truth, { marks });
    this.truthMap.canvas.dataset.winnerArm = winner ? String(winner.decision.arm) : '';
    const top = Math.max(3, ...race.lanes.map((l) => l.curve[l.curve.length - 1][1]));
    chart(this.el.curve, {
      x: [0, Math.max(5, ...race.lanes.map((l) => l.curve[l.curve.length - 1][0]))],
      y: [0, top],
      xLabel: 'training picks',
      yLabel: 'successes',
      integerX: true,
      integerY: true,
      lines: race.lanes.map((l) => ({ name: this.names[l.algorithm] ?? l.algorithm, colour: ALGORITHM_COLOURS[l.algorithm] || '#333', points: l.curve })),
    });
    const over = raceOver(race);
    this.el.verdict.replaceChildren(...(over ? text.raceVerdict(race, winner, this.names) : []));
    this.el.verdict.dataset.done = over ? '1' : '';
  }

  /** Describes the arm under CSS pixel (x, y) of the race's truth map. */
  hover(truth, x, y) {
    const arm = this.truthMap.armAt(x, y);
    if (arm == null) this.el.hover.innerHTML = '&nbsp;';
    else this.el.hover.textContent = text.truthArmDescription(arm, truth, null, this.grid);
  }

  /** The comparison's chart and table of `report` (null before the first), with `objects` the catalog. */
  compare(report, objects) {
    renderComparison(this.el.compare, report, this.names);
    this.el.table.replaceChildren(...(report ? text.compareRows(report, this.names) : []));
    if (report) this.el.compareInfo.textContent = text.compareNote(report, objects, this.names);
  }
}
