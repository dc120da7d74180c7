// The tour's drawing: the list of steps (view "Tour of the paper", each a link to its address) and the bar
// above the learning view with the step's captions, its buttons and its status line.

import { stepAddress } from './steps.js';

export class TourView {
  constructor(doc = document) {
    const $ = (id) => doc.getElementById(id);
    this.el = {
      list: $('tour-list'), bar: $('tour-bar'), count: $('tour-count'), title: $('tour-title'), paper: $('tour-paper'),
      here: $('tour-here'), status: $('tour-status'), prev: $('btn-tour-prev'), next: $('btn-tour-next'),
    };
  }

  /** The list of `steps`, each with its captions and a link to its address. */
  list(steps) {
    this.el.list.replaceChildren(...steps.map((step) => {
      const li = document.createElement('li');
      const a = Object.assign(document.createElement('a'), { href: stepAddress(step), textContent: step.title });
      const paper = Object.assign(document.createElement('p'), { textContent: step.paper });
      const here = Object.assign(document.createElement('p'), { textContent: step.here, className: 'here' });
      li.append(a, paper, here);
      return li;
    }));
  }

  /** The bar of step `step` (index `i` of `n`; null hides it) and its status `note`. */
  bar(step, i, n, note) {
    const { el } = this;
    el.bar.hidden = !step;
    if (!step) return;
    el.bar.dataset.step = step.id;
    el.count.textContent = `Tour, step ${i + 1} of ${n}:`;
    el.title.textContent = step.title;
    el.paper.textContent = `The paper: ${step.paper}`;
    el.here.textContent = `Here: ${step.here}`;
    el.prev.disabled = i === 0;
    el.next.disabled = i === n - 1;
    this.status(note);
  }

  status(note) {
    this.el.status.textContent = note;
  }
}
