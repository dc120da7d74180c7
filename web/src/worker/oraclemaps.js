// The oracle maps (data/oracle/ of the repository: every inner arm's true success rate of an object, measured
// by `grasp-bandit oracle`) as the page fetches them: the list of maps (data/oracle-maps.json, made from the
// folder by web/serve.mjs and scripts/site.mjs) and the map files, each fetched once. Runs in the worker
// (worker.js), which hands the parsed files to the core; the page itself never reads a rate from a file.

/** Where the maps are, relative to this module (so the page works from any folder of a host). */
const INDEX_URL = new URL('../../data/oracle-maps.json', import.meta.url);
const MAPS_URL = new URL('../../data/oracle/', import.meta.url);

let index = null;
const files = new Map();

async function fetchOk(url, what) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${what} could not be loaded from ${url.pathname} (HTTP ${r.status})`);
  return r;
}

/** The maps there are: [{object, file}] (object ids, one map each). Fetched once. */
export function mapIndex() {
  index ??= fetchOk(INDEX_URL, 'The list of oracle maps').then((r) => r.json()).then(({ maps }) => maps);
  // A failed fetch is not kept: the next call tries again.
  index.catch(() => { index = null; });
  return index;
}

/** The parsed map file of catalog object `object` (its `rates`, `object`, and whatever else the file holds). */
export async function loadMap(object) {
  const entry = (await mapIndex()).find((m) => m.object === object);
  if (!entry) throw new Error(`there is no oracle map of ${object}`);
  if (!files.has(entry.file)) {
    const p = fetchOk(new URL(entry.file, MAPS_URL), `The oracle map of ${object}`).then((r) => {
      // Maps stored compressed (`.json.gz`) are unpacked here: a static host serves them as they are.
      if (!entry.file.endsWith('.gz')) return r.json();
      return new Response(r.body.pipeThrough(new DecompressionStream('gzip'))).json();
    });
    files.set(entry.file, p);
    p.catch(() => files.delete(entry.file));
  }
  return files.get(entry.file);
}

/** Every map file, in the index's order. */
export async function loadAllMaps() {
  return Promise.all((await mapIndex()).map((m) => loadMap(m.object)));
}
