// The list of oracle maps the page may load (Node, for web/serve.mjs and scripts/site.mjs): every map file in
// a folder (data/oracle/: `<object>.json`, or `.json.gz` if the maps are stored compressed), with the object
// each file says it is of. The list is made from the folder whenever it is served or the site is built, so it
// cannot go stale when maps are added or regenerated; it is not kept in data/oracle/ itself, where the CLI
// reads every .json file as a map.

import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { gunzipSync } from 'node:zlib';

/** File names the page and the site take as maps. */
export const isMapFile = (name) => /\.json(\.gz)?$/.test(name);

/** `{maps: [{object, file}]}` of the map files in `dir`, sorted by file name; [] if `dir` does not exist. */
export function oracleIndex(dir) {
  let names;
  try {
    names = readdirSync(dir).filter(isMapFile).sort();
  } catch (e) {
    if (e.code === 'ENOENT') return { maps: [] };
    throw e;
  }
  return {
    maps: names.map((file) => {
      const bytes = readFileSync(join(dir, file));
      const text = (file.endsWith('.gz') ? gunzipSync(bytes) : bytes).toString('utf8');
      let object;
      try {
        ({ object } = JSON.parse(text));
      } catch (e) {
        throw new Error(`${join(dir, file)} is not JSON: ${e.message}`);
      }
      if (typeof object !== 'string') throw new Error(`${join(dir, file)} has no "object" field naming its object`);
      return { object, file };
    }),
  };
}
