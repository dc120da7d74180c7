// Table 1 as files and as a command: the JSON document `grasp-bandit table1 --json` prints for the same run
// (the core's table1Report under the CLI's `produced_by`), a CSV of its rows, and the command line that gives
// the same rows natively. Plain data in, text out.

/** The catalog ids `chosen` as the CLI's `--objects` names them: none when they are the whole catalog in order. */
function objectsArgument(chosen, catalog) {
  const all = catalog.map((o) => o.id);
  return chosen.length === all.length && chosen.every((id, i) => id === all[i]) ? [] : ['--objects', chosen.join(',')];
}

/** The arguments of the `grasp-bandit` command that runs Table 1 for `config` over `chosen` (catalog ids). */
export function table1Arguments(config, chosen, catalog) {
  const trial = config.trial ? ['--trial', JSON.stringify(config.trial)] : [];
  return ['table1', '--seed', String(config.seed), '--algorithm', config.algorithm, ...objectsArgument(chosen, catalog), ...trial, '--json'];
}

/** An argument as a POSIX shell reads it back: in single quotes unless it is plain. */
const quoted = (a) => (/^[\w.,:=/-]+$/.test(a) ? a : `'${a.replaceAll("'", "'\\''")}'`);

/** That command as one line, with a note when the what-if changed what no option of it can. */
export const table1Command = (config, chosen, catalog) =>
  `grasp-bandit ${table1Arguments(config, chosen, catalog).map(quoted).join(' ')}` +
  (config.object_override ? ' (the object\'s mass factor has no command-line option: the command runs the catalog\'s objects)' : '');

/**
 * The JSON document of Table 1 run `t` (state.js table1State) in the CLI's shape (docs/cli.md, `table1`):
 * `produced_by` (`catalog` the core's objects; the command that gives the same rows, the core's version, seeds, params and settings with
 * the defaults filled in), then the core's report: the table's fields, `runs` and `over_seeds`.
 */
export function table1Document(t, core, catalog) {
  const { config } = t;
  return {
    produced_by: {
      program: 'grasp-bandit',
      version: core.version,
      command: 'table1',
      arguments: table1Arguments(config, t.objects, catalog),
      seeds: [config.seed],
      params: config.params,
      settings: {
        algorithm: config.algorithm, objects: t.objects, trial: { ...core.defaults.session.trial, ...config.trial },
        // Not a setting of the command line: present only when the what-if changed the objects.
        ...(config.object_override ? { object_override: config.object_override } : {}),
      },
    },
    ...t.report,
  };
}

const CSV_COLUMNS = ['id', 'name', 'block', 'prior_arm', 'decision', 'decided_arm', 'prior_successes', 'prior_picks',
  'training_successes', 'training_picks', 'marginal_successes', 'marginal_picks', 'paper_prior_successes',
  'paper_prior_picks', 'paper_training_successes', 'paper_training_picks', 'paper_marginal_successes', 'paper_marginal_picks'];

/** A CSV field: quoted when it holds a comma, a quote or a line break. */
const field = (v) => {
  const s = v == null ? '' : String(v);
  return /[",\n]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s;
};

/** The rows of `report` (the core's table1Report, the CLI's block order) as CSV, one line per object, counts split. */
export function table1Csv(report) {
  const lines = [CSV_COLUMNS.join(',')];
  for (const r of report.objects) {
    const p = r.paper;
    lines.push([r.id, r.name, r.block, r.prior_arm, r.decision.kind, r.decision.arm, ...r.prior, ...r.training, ...r.marginal,
      ...(p ? [...p.prior, ...p.training, ...p.marginal] : ['', '', '', '', '', ''])].map(field).join(','));
  }
  return `${lines.join('\n')}\n`;
}
