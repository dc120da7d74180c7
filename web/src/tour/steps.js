// The tour's steps: the paper's examples, each as what the paper reports (in our words), what the simulator
// does with the step's scripted run (measured), and the run itself (object, seed, picks). This module is
// data only, so the captions can follow the physics: rerun a step (`node scripts/tour-check.mjs`, or the
// e2e test, which plays every step and compares it with `expect`) and update `here` and `expect` together.
//
// `picks`: a number of single picks (animated), or 'decision' (run until the algorithm decides).
// `expect`: what the run gave when `here` was written: the decision's kind and the training count
// [successes, picks]. `algorithm` defaults to the core's (PCB).

export const STEPS = Object.freeze([
  {
    id: 'ruler',
    title: "Figure 1: the ruler",
    object: 'ruler',
    seed: 2,
    picks: 'decision',
    paper: 'Before learning, the robot grasped the ruler near one end; as it lifted, the ruler twisted out of ' +
      'the fingers and fell. After learning it grasped the ruler near its middle, where it balances. ' +
      '(Table 1: 6 of 10 picks at the prior\'s grasp, 7 of 10 at the learned one.)',
    here: "The ruler does not twist out here: the simulated ruler, a 34 g wooden one, is held even 7 cm " +
      "from its middle (a 102 g one twists out there: the next step, a what-if, shows it). What the first grasps do instead: the prior's " +
      "favourites (arm 806 and on) lie 1 cm to the side of the ruler's centre line, so one pad lands on the " +
      "25 mm wide ruler and the fingers close on nothing; PCB rejects each at its first failure (20 misses) " +
      "until arm 882, on the centre line at the ruler's middle, holds three times and is accepted after 23 " +
      "picks: 0 of 10 at the prior's grasp, 10 of 10 at the learned one. At seed 1 the same happens in 11 " +
      "picks (arm 886). For the twist-out itself, see the garlic press (measured 2026-12-21).",
    expect: { decision: 'accepted', training: [3, 23] },
  },
  {
    id: 'ruler-heavy',
    title: 'What if: the ruler three times as heavy',
    object: 'ruler',
    seed: 2,
    picks: 'decision',
    // Not the paper's setting: the what-if panel's mass factor, and the arm its batch picks (cell 3, 10 at the
    // orientation that closes across the ruler: 7 cm from its middle).
    whatIf: { values: { mass_factor: 3 }, cell: [3, 10, 2] },
    paper: 'The paper\'s ruler twisted out of the fingers when the robot grasped it near one end (Figure 1); ' +
      'the simulated 34 g ruler does not (the step before).',
    here: "Not the paper's setting: the ruler's mass times 3 (102 g instead of the catalog's 34 g), set in the " +
      "what-if panel's mass factor, its centre of mass kept. After the run, the panel picks arm 854, 7 cm from " +
      "the ruler's middle (cell 3, 10, closing across it), 20 times with each mass, with the same seeds: 20 of " +
      "20 hold at 34 g, 0 of 20 at 102 g, which twists out of the pads as the paper's ruler did (at twice the " +
      "mass 19 and 16 of 20 still hold at the two ends, at 2.5 times 7 and 2). The learning run itself is the " +
      "ruler step's: the prior's favourites miss the centre line and fail at the close whatever the mass, and " +
      "arm 882 at the middle holds three times and is accepted after 23 picks, 10 of 10 at the check " +
      "(measured 2026-12-25).",
    expect: { decision: 'accepted', training: [3, 23], batch: { paper: [20, 20], changed: [0, 20] } },
  },
  {
    id: 'triangle-block',
    title: 'The triangle block: sloped sides',
    object: 'triangle-block',
    seed: 1,
    picks: 'decision',
    paper: 'The prior\'s first grasps closed on the sloped sides: the fingers slid up the slopes and pinched the ' +
      'block out. The robot kept trying until it gripped the two parallel sides, flush with the fingers ' +
      '(0 of 10 before learning, 7 of 10 after).',
    here: "Here no grasp is found. 27 picks close on nothing and 23 let the block slip as it lifts; the grasps " +
      "on its parallel faces, which hold in about half of the picks, are rejected at their first failure, " +
      "so PCB spends its 50 picks without a success and returns arm 798 (0 of 10 at the check, measured " +
      "2026-12-21).",
    expect: { decision: 'budget', training: [0, 50] },
  },
  {
    id: 'round-salt-shaker',
    title: 'The round salt shaker: dome and handle',
    object: 'round-salt-shaker',
    seed: 1,
    picks: 'decision',
    paper: 'The robot first tried to grip the round plastic dome, which cannot be held, and tried on until it ' +
      'found a grasp on the handle (1 of 10 before learning, 9 of 10 after, in 16 training picks).',
    here: "The dome story does not happen here: the prior's favourite grasp (arm 902) holds three times at once" +
      " and is accepted after 3 picks, 10 of 10 at the check. The simulated shaker's dome does not draw the" +
      " prior's first grasp (measured 2026-12-21).",
    expect: { decision: 'accepted', training: [3, 3] },
  },
  {
    id: 'clear-pitcher',
    title: 'The clear pitcher: what the IR cannot see',
    object: 'clear-pitcher',
    seed: 1,
    picks: 'decision',
    paper: 'The IR beam passes through clear plastic, so the scan, the depth map and the prior miss most of ' +
      'the pitcher, and servoing on it was imprecise: learning gained little (4 of 10 before, 4 of 10 after).',
    here: "The IR misses the pitcher's clear parts here too (the scan view's hollow grey dots), but the " +
      "grasp the prior builds from what it does see (arm 902) holds three times and is accepted after 3 " +
      "picks, 9 of 10 at the check. The servo's error does grow here where the IR sees little (three times " +
      "the ±3 mm for an object it cannot see at all; the pitcher's handle alone is seen), but this grasp, " +
      "across the handle, has room for it (measured 2026-12-21).",
    expect: { decision: 'accepted', training: [3, 3] },
  },
  {
    id: 'garlic-press',
    title: 'The garlic press: heavy, twisted out',
    object: 'garlic-press',
    seed: 1,
    picks: 'decision',
    paper: 'Simple in shape but heavy: grasps that would have held a lighter object let the shake throw the ' +
      'press out of the fingers, and even after 50 training picks only 2 of 10 held.',
    here: "Here the press shows what the paper's ruler did. Its mass sits at the chamber end, and the " +
      "prior's favourite grasp (arm 906) is far out on the handles, 9 cm from the centre of mass: as the arm " +
      "lifts, the press twists out of the pads and slips; so does the next (arm 902). Arm 882, nearer the " +
      "chamber, holds three times and is accepted after 5 picks: 0 of 10 at the prior's grasp, 10 of 10 at " +
      "the learned one. Near its centre of mass the rubber pads hold it through the shake (measured " +
      "2026-12-21).",
    expect: { decision: 'accepted', training: [3, 5] },
  },
  {
    id: 'shoe',
    title: 'The shoe: the prior is right at once',
    object: 'shoe',
    seed: 1,
    picks: 'decision',
    paper: 'For nine objects the prior\'s first grasp succeeded three times in a row, and PCB accepted it at ' +
      'once; the shoe then held in 10 of 10 picks. Three successes do not prove a grasp perfect: other ' +
      'objects of that group held in only 5 of 10.',
    here: "As in the paper: the prior's favourite grasp (arm 610) succeeds three times in a row, PCB accepts it" +
      " after 3 picks, and it holds 10 of 10 at the check (measured 2026-12-21).",
    expect: { decision: 'accepted', training: [3, 3] },
  },
]);

/** The address of a step (a URL fragment a teacher can link to). */
export const stepAddress = (step) => `#tour/${step.id}`;

/** The step an address names (`#tour/ruler`), or null. */
export function stepAt(hash) {
  const m = /^#tour\/(.+)$/.exec(hash);
  return (m && STEPS.find((s) => s.id === decodeURIComponent(m[1]))) || null;
}
