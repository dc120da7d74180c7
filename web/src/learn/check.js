// Table 1's Prior vs Marginal check of a decided session, spread over the worker pool (pool/pool.js).

/**
 * `picks` check picks at the prior's best arm (the Prior round) and at the decided arm (the Marginal round)
 * for session config `config`. The core seeds every check pick from the session seed, the round, the arm and
 * the pick number only (crate/session: `check_arm`), so each round is a task any worker can run with the
 * count the session's own worker would get. A session that keeps its first grasp (`keepsFirst`, the core's
 * rule for the top block) reports its Prior round as Marginal, as `evaluateObject` does, so it needs one task.
 * Resolves to {prior, marginal: {arm, successes, picks}, workers}.
 */
export async function priorVsMarginal(pool, { config, priorArm, decidedArm, picks, keepsFirst }) {
  const rounds = checkRounds(priorArm, decidedArm, keepsFirst);
  const { results, workers } = await pool.map(rounds.map((r) => ({ op: 'checkArm', args: { config, picks, ...r } })));
  return { prior: results[0], marginal: results[results.length - 1], workers };
}

/** The check's rounds: the Prior one, then the Marginal one unless the first grasp is kept. */
export const checkRounds = (priorArm, decidedArm, keepsFirst) =>
  keepsFirst ? [{ arm: priorArm, marginal: false }] : [{ arm: priorArm, marginal: false }, { arm: decidedArm, marginal: true }];
