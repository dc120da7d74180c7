// Table 1's Prior vs Marginal check of a decided session, spread over the worker pool (pool.js).

/**
 * `picks` check picks at the prior's best arm (column Prior) and at the decided arm (Marginal) for session
 * config `config`. The core seeds every check pick from the session seed, the arm and the pick number only
 * (crate/session: `check_arm`), so each arm is a task any worker can run with the count the session's own
 * worker would get, and an arm that is both the prior's and the decided one is picked once, not twice.
 * Resolves to {prior, marginal: {arm, successes, picks}, workers}.
 */
export async function priorVsMarginal(pool, { config, priorArm, decidedArm, picks }) {
  const arms = checkArms(priorArm, decidedArm);
  const { results, workers } = await pool.map(arms.map((arm) => ({ op: 'checkArm', args: { config, arm, picks } })));
  const at = (arm) => results[arms.indexOf(arm)];
  return { prior: at(priorArm), marginal: at(decidedArm), workers };
}

/** The arms the check picks at: the prior's and the decided one, once each. */
export const checkArms = (priorArm, decidedArm) => [...new Set([priorArm, decidedArm])];
