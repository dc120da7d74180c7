// The oracle maps of a folder (Node, for web/serve.mjs, scripts/site.mjs and the tests): every map file in it
// (data/oracle/: `<object>.json`, or `.json.gz` if the maps are stored compressed), with the object each file
// says it is of. The list is made from the folder whenever it is served or the site is built, so it cannot
// go stale when maps are added or regenerated; it is not kept in data/oracle/ itself, where the CLI reads
// every .json file as a map.

import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { gunzipSync } from 'node:zlib';

/** File names the page and the site take as maps. */
export const isMapFile = (name) => /\.json(\.gz)?$/.test(name);

/** Map file `file` of `dir`, parsed (unpacked first if it is `.json.gz`). */
export function readMap(dir, file) {
  const bytes = readFileSync(join(dir, file));
  const text = (file.endsWith('.gz') ? gunzipSync(bytes) : bytes).toString('utf8');
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new Error(`${join(dir, file)} is not JSON: ${e.message}`);
  }
}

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
      const { object } = readMap(dir, file);
      if (typeof object !== 'string') throw new Error(`${join(dir, file)} has no "object" field naming its object`);
      return { object, file };
    }),
  };
}

/** Every map of `dir`, parsed, by object id (what the page can load from that folder). */
export function readMaps(dir) {
  return Object.fromEntries(oracleIndex(dir).maps.map(({ object, file }) => [object, readMap(dir, file)]));
}
