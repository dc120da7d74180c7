// The page's colours: the Okabe-Ito palette (Okabe and Ito, "Color Universal Design", 2008), eight colours
// that readers with any of the common colour-vision deficiencies still tell apart, and viridis (maps.js
// `ramp`) for continuous values. Every state a colour shows is also told by a mark or a dash pattern, so
// nothing depends on colour alone.

export const OKABE_ITO = Object.freeze({
  black: '#000000',
  orange: '#E69F00',
  skyBlue: '#56B4E9',
  bluishGreen: '#009E73',
  yellow: '#F0E442',
  blue: '#0072B2',
  vermillion: '#D55E00',
  reddishPurple: '#CC79A7',
});

/** The arm states' colours (their marks are drawn by maps.js and shown in the legend). */
export const STATE_COLOURS = Object.freeze({
  trying: OKABE_ITO.orange,
  rejected: OKABE_ITO.vermillion,
  accepted: OKABE_ITO.bluishGreen,
});

/** Successes and failures wherever both are drawn (failures also dashed). */
export const SUCCESS = OKABE_ITO.bluishGreen;
export const FAILURE = OKABE_ITO.vermillion;

/** Outlines on the arm and truth maps: the prior's favourite, the learned (or winning) arm, another arm. */
export const MARKS = Object.freeze({ prior: OKABE_ITO.blue, learned: OKABE_ITO.bluishGreen, other: OKABE_ITO.orange, latest: OKABE_ITO.black });

/** One colour per algorithm, in every chart and lane heading. */
export const ALGORITHM_COLOURS = Object.freeze({
  pcb: OKABE_ITO.reddishPurple,
  ocb: OKABE_ITO.blue,
  'ocb-tight': OKABE_ITO.skyBlue,
  hdoc: OKABE_ITO.vermillion,
  thompson: OKABE_ITO.bluishGreen,
  uniform: '#777777',
  'neighbour-pcb': OKABE_ITO.orange,
});
