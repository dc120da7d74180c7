// The "what if" settings as data: the changed values by the name of their row in the core's tables (the trial
// settings' `trialSettingsTable()`, `pad_friction_range[1]` for an array's element, and the object override's
// `objectOverrideTable()`), laid into the partial config the core's LearningSession and evaluateObject take,
// and written to and read from the page's address. Plain data in and out: no DOM, no worker.

/** `pad_friction_range[1]` -> ['pad_friction_range', 1]; a plain name -> [name, null]. */
export function fieldOf(name) {
  const m = /^(\w+)\[(\d+)\]$/.exec(name);
  return m ? [m[1], Number(m[2])] : [name, null];
}

/**
 * A setting's value as text: a number as the shortest decimal that is the same f32 (the core holds the trial
 * settings as f32, which JS receives widened: 0.003 arrives as 0.003000000026077032), a name as it is.
 */
export function valueText(value) {
  if (typeof value !== 'number' || !Number.isFinite(value)) return String(value);
  for (let digits = 1; digits <= 17; digits++) {
    const text = String(Number(value.toPrecision(digits)));
    if (Math.fround(Number(text)) === Math.fround(value)) return text;
  }
  return String(value);
}

/** Whether `value` is `row`'s default (a number compared as the f32 the core holds, a name as given). */
export function isDefault(row, value) {
  if (typeof row.default === 'number') return Math.fround(Number(value)) === Math.fround(row.default);
  return String(value) === String(row.default);
}

/**
 * `text` (a field's value) as the setting's value: a number for a numeric row, a boolean for a switch, the name
 * for a row of names.
 * A field left empty or not a number is given to the core as written, so that its refusal names the field.
 */
export function parseValue(row, text) {
  // A switch's choice is the text of `true` or `false`; the core takes the boolean.
  if (typeof row.default === 'boolean') return text === 'true' ? true : text === 'false' ? false : text;
  if (typeof row.default !== 'number') return text;
  const t = String(text).trim();
  return t !== '' && Number.isFinite(Number(t)) ? Number(t) : t;
}

/**
 * The partial config of the changed `values` ({name: value}): `{trial, object_override}`, each only when one
 * of its fields changed (an array field gets the defaults of its other elements from `trialRows`).
 */
export function configPatch(values, trialRows, overrideRows) {
  const patch = {};
  for (const [name, value] of Object.entries(values)) {
    const over = overrideRows.find((r) => r.name === name);
    if (over) {
      patch.object_override = { ...patch.object_override, [name]: value };
      continue;
    }
    const [field, index] = fieldOf(name);
    patch.trial ??= {};
    if (index === null) patch.trial[field] = value;
    else {
      const elements = patch.trial[field] ?? trialRows.filter((r) => fieldOf(r.name)[0] === field).map((r) => r.default);
      elements[index] = value;
      patch.trial[field] = elements;
    }
  }
  return patch;
}

/** `config` without the what-if's changes: the paper's settings for the same object, algorithm, seed and parameters. */
export function paperConfig(config) {
  const { trial, object_override, ...rest } = config;
  return rest;
}

/** The changed values in words: `grip_force_n 4 N, mass_factor 3` (empty when nothing changed). */
export function describeChanges(values, rows) {
  return Object.entries(values).map(([name, value]) => {
    const unit = rows.find((r) => r.name === name)?.unit;
    return `${name} ${value}${unit ? ` ${unit}` : ''}`;
  }).join(', ');
}

/** The address prefix of a what-if: `#what-if?object=ruler&seed=2&arm=886&mass_factor=3`. */
export const WHAT_IF = '#what-if';

/** The address of a what-if: the session's object and seed, the arm under study (if any) and every changed value. */
export function whatIfAddress({ object, seed, arm }, values) {
  const q = new URLSearchParams({ object, seed: String(seed) });
  if (arm != null) q.set('arm', String(arm));
  for (const [name, value] of Object.entries(values)) q.set(name, String(value));
  return `${WHAT_IF}?${q}`;
}

/**
 * The what-if an address names, or null: {object, seed, arm, values}. A name no table has is kept out and
 * reported in `unknown` (the page says so rather than silently run something else).
 */
export function whatIfAt(hash, rows) {
  if (!hash.startsWith(`${WHAT_IF}?`) && hash !== WHAT_IF) return null;
  const q = new URLSearchParams(hash.slice(WHAT_IF.length + 1));
  const out = { object: null, seed: null, arm: null, values: {}, unknown: [] };
  for (const [name, text] of q) {
    if (name === 'object') out.object = text;
    else if (name === 'seed') out.seed = Number(text);
    else if (name === 'arm') out.arm = Number(text);
    else {
      const row = rows.find((r) => r.name === name);
      if (!row) out.unknown.push(name);
      else if (!isDefault(row, parseValue(row, text))) out.values[name] = parseValue(row, text);
    }
  }
  return out;
}
