// The only module that imports the wasm package (crate/wasm/, generated pkg/grasp_bandit.d.ts). It turns
// the wasm API into the few plain-data operations the page needs and runs inside the Web Worker
// (worker.js), so everything it returns must be structured-cloneable: plain objects, arrays, typed arrays.
// The package's classes are wrapped, used and freed in the worker's modules learning.js (LearningSession,
// Scan) and oraclelane.js (OracleBench, OracleSession), which get the loaded package from `api()`.
//
// No pipeline logic lives here: every decision (next arm, accept/reject, pick outcome, study numbers)
// comes from the wasm core. This module calls the exports and converts layouts. The package is built from
// the same commit as the page, so every export named here exists.

/**
 * Where the wasm package is served: `pkg/` beside `src/` (web/serve.mjs maps it to the repository's pkg/;
 * `make site` copies it there), so the page works from any folder of any static host.
 */
const PKG_URL = new URL('../../pkg/grasp_bandit.js', import.meta.url).href;

let wasm = null;

/** The loaded package, for the modules that wrap its classes (learning.js, oraclelane.js). */
export const api = () => wasm;

/**
 * Loads and instantiates the wasm module. Returns what the page shows before any session: the core's
 * version, the grid (see `grid()`), the trial settings a reader may change (`trialSettingsTable()`: name, unit,
 * default, allowed range or values, basis, meaning) and the object override's (`objectOverrideTable()`), the Table 1 protocol's constants (`protocolInfo()`: {check_picks, blocks
 * with their headings, marginal_tolerance}), the paper's Table 1 (`paperTable1()`: its rows in its order), the
 * oracle bandit's default config (`defaultOracleBanditConfig()`), the default of every config
 * (`configDefaults()`: the paper's parameters, the study's runs and family, the session's seed...), the
 * algorithms and the study's instance families in words (`algorithms()`, `studyFamilies()`) and the
 * simulated gripper's geometry (`gripperGeometry()`).
 */
export async function load() {
  try {
    wasm = await import(PKG_URL);
  } catch (e) {
    throw new Error(`The WebAssembly package could not be loaded from ${PKG_URL} (${e.message}). ` +
      'Run `make demo` in the repository: it builds the package (pkg/) and serves the page.');
  }
  try {
    await wasm.default();
  } catch (e) {
    throw new Error(`The WebAssembly module failed to start (${e.message}). Rebuild it with \`make demo\` and reload.`);
  }
  return {
    version: wasm.version(),
    grid: grid(),
    protocol: wasm.protocolInfo(),
    paper: wasm.paperTable1(),
    settings: wasm.trialSettingsTable(),
    overrides: wasm.objectOverrideTable(),
    oracle: wasm.defaultOracleBanditConfig(),
    defaults: wasm.configDefaults(),
    algorithms: wasm.algorithms(),
    families: wasm.studyFamilies(),
    gripper: wasm.gripperGeometry(),
  };
}

/**
 * The arm grid as the core defines it, for the page's ui/grid.js: `gridInfo()` ({grid_cells, orientations,
 * arm_count, cell_size_m}) and, from `armToGrasp` of every arm, each arm's cell and orientation (Uint8Arrays
 * by arm id: ix, iy, orientation) and each orientation's closing direction (closing_rad by orientation). The
 * page never computes an arm id itself, so the core's arm layout is written down in one place only.
 */
function grid() {
  const info = wasm.gridInfo();
  const ix = new Uint8Array(info.arm_count), iy = new Uint8Array(info.arm_count);
  const orientation = new Uint8Array(info.arm_count), closing_rad = new Float32Array(info.orientations);
  for (let arm = 0; arm < info.arm_count; arm++) {
    const g = wasm.armToGrasp(arm);
    ix[arm] = g.ix;
    iy[arm] = g.iy;
    orientation[arm] = g.orientation;
    closing_rad[g.orientation] = g.closing_rad;
  }
  return { ...info, ix, iy, orientation, closing_rad };
}

// ---------------------------------------------------------------- catalog

/**
 * The 30 objects as `objects()` lists them ({id, name, mass_kg, parts (a count), transparent_parts, material,
 * size_m, description}), with the part geometry from `objectSpec(id)` under `shapes` (the catalog's Part
 * records: {shape: {kind, ...}, translation_m, rotation_rad as a scaled axis, transparent, ...}, z up).
 */
export function catalog() {
  return wasm.objects().map((o) => ({
    ...o,
    shapes: wasm.objectSpec(o.id).parts,
  }));
}

// ---------------------------------------------------------------- Table 1

/**
 * One object's row of Table 1 for session config `config` (the core's `evaluateObject`: scan, 10 Prior picks,
 * training to a decision, 10 Marginal picks), the row `grasp-bandit table1 --json` gives for the same config.
 */
export function evaluateObject(config) {
  return wasm.evaluateObject(config);
}

/**
 * The table of finished rows `rows` (evaluateObject's, one config) with the CLI's summaries
 * (`table1Report`): the body of `grasp-bandit table1 --json` (rows in block order, totals, `runs`, `over_seeds`
 * with each block's rates and the agreement counts).
 */
export function table1Report(rows, config) {
  return wasm.table1Report(rows, config);
}

/** `successes` of `picks` as a rate with the core's 95 % Wilson interval ({rate, low, high}). */
export function rateInterval(successes, picks) {
  return wasm.rateInterval(successes, picks);
}

// ---------------------------------------------------------------- policy, study

/** The policy table for `params` up to `maxCount` successes / failures: {table, rules} from the core. */
export function policyTable(params, maxCount) {
  const { k, accept, reject, epsilon } = params;
  return wasm.policyTable({ k, accept, reject, epsilon, max_count: maxCount });
}

/**
 * The simulation study (paper Section 4.1) with the core's default parameters, `runs` runs from `seed`
 * on instance family `family`. `onProgress(done, total)` is the core's per-run callback. The result is
 * the CLI's `study --json` document.
 */
export function study({ runs, seed, family }, onProgress) {
  const config = { ...wasm.defaultStudyConfig(), runs: Number(runs), seed: Number(seed), family };
  return wasm.runStudy(config, onProgress);
}

// ---------------------------------------------------------------- oracle bandit

/**
 * An oracle map file (data/oracle/*.json, parsed) checked by the core and laid out by grasp arm id:
 * {object, rates (Float64Array), covered (Uint8Array, 1 where the map measured the arm), arms, best_arm,
 * best_rate}.
 */
export function truthMap(file) {
  const m = wasm.oracleMap(file);
  return { ...m, rates: Float64Array.from(m.rates), covered: Uint8Array.from(m.covered, Number) };
}

/**
 * The winner among decided runs on one oracle bandit (their `finish()` results), by the core's rule: a lane
 * index, or null for a draw.
 */
export function raceWinner(results) {
  return wasm.raceWinner(results) ?? null;
}

/**
 * The oracle bandit's benchmark (`oracleBandit`): every algorithm of `request.config` through the Table 1
 * protocol on the maps of `request.maps`. `onProgress(done, total)` after each algorithm on each object.
 */
export function oracleBandit(request, onProgress) {
  return wasm.oracleBandit(request, onProgress);
}
