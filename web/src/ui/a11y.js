// Keyboard patterns of the page's composite controls (WAI-ARIA Authoring Practices): one Tab stop for a
// group, the arrow keys inside it. The object list is a radio group and the views are a tab list.

/**
 * Roving focus over `items()` (the elements of a group): only the current one is in the Tab order, the
 * arrow keys (and Home, End) move to the previous or next one and `choose` it.
 */
function roving(container, items, isCurrent, choose) {
  const sync = () => {
    const all = items();
    const current = all.find(isCurrent) ?? all[0];
    for (const el of all) el.tabIndex = el === current ? 0 : -1;
  };
  container.addEventListener('keydown', (ev) => {
    const all = items();
    const i = all.indexOf(document.activeElement);
    if (i < 0) return;
    const step = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1 }[ev.key];
    const to = ev.key === 'Home' ? 0 : ev.key === 'End' ? all.length - 1 : step ? (i + step + all.length) % all.length : null;
    if (to == null) return;
    ev.preventDefault();
    all[to].focus();
    choose(all[to]);
  });
  new MutationObserver(sync).observe(container, { subtree: true, attributes: true, attributeFilter: ['aria-checked', 'aria-selected'] });
  sync();
}

/** The buttons of `container` (role="radiogroup") as one radio group: `aria-checked` marks the chosen one. */
export function radioGroup(container) {
  const items = () => [...container.querySelectorAll('[role="radio"]')];
  roving(container, items, (el) => el.getAttribute('aria-checked') === 'true', (el) => el.click());
}

/** The tabs of `tablist`: `onSelect(tab)` when one is clicked or reached with the arrow keys. */
export function tabList(tablist, onSelect) {
  const items = () => [...tablist.querySelectorAll('[role="tab"]')];
  for (const t of items()) t.addEventListener('click', () => onSelect(t));
  roving(tablist, items, (el) => el.getAttribute('aria-selected') === 'true', onSelect);
}
