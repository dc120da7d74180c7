// The study view: the controls filled from the core (the study's default runs, seed and family, the
// families in words), Figure 4 and the results table of the core's study document, and the status line.

import { renderStudy } from './figure4.js';
import { row } from '../ui/build.js';

export class StudyView {
  constructor(doc = document) {
    const $ = (id) => doc.getElementById(id);
    this.el = { runs: $('st-runs'), seed: $('st-seed'), family: $('st-family'), info: $('st-info'), progress: $('st-progress'), chart: $('cv-study'), table: $('st-table').querySelector('tbody'), view: $('view-study') };
  }

  /** The controls at the core's defaults (`configDefaults().study`) and its families (`studyFamilies()`). */
  setup(defaults, families) {
    const { el } = this;
    el.family.replaceChildren(...families.map((f) => new Option(`${f.id}: ${f.summary}`, f.id)));
    el.family.value = defaults.family;
    el.runs.value = String(defaults.runs);
    el.seed.value = String(defaults.seed);
  }

  /** The study the controls ask for: {runs, seed, family}. */
  request() {
    return { runs: Number(this.el.runs.value), seed: Number(this.el.seed.value), family: this.el.family.value };
  }

  /** The status line and progress bar of `study` (state.js `study`). */
  status(study) {
    this.el.info.textContent = study.note;
    this.el.progress.value = study.progress;
  }

  /** The status, and the chart and the table if the view is shown (a hidden canvas has no size). */
  draw(study) {
    this.status(study);
    if (this.el.view.hidden) return;
    renderStudy(this.el.chart, study.doc);
    this.el.table.replaceChildren(...studyRows(study.doc));
  }
}

/** The rows of the study's results table (the core's study document). */
export function studyRows(doc) {
  const fmt = (v, d = 2) => (v == null ? '–' : Number(v).toFixed(d));
  return (doc.results || []).map((r) => row([r.algorithm, r.prior_quality ?? '–', r.budget ?? '–',
    fmt(r.mean_pulls, 1), fmt(r.pulls_ci95, 1), fmt(r.accuracy), fmt(r.mean_regret, 3)]));
}
