// Assembles the demo as a static folder that any static host serves as it is (a GitHub Pages branch, an S3
// bucket, `python3 -m http.server`): the page (web/index.html, style.css, src/), the wasm package (pkg/), the
// parts of three.js the page imports, and the oracle maps (data/oracle/) with their list
// (data/oracle-maps.json, web/oracle-index.mjs), at the same relative paths as under web/serve.mjs.
// Usage: node scripts/site.mjs [--out web/dist]   (after scripts/build-pkg.sh and `npm ci` in web/;
// `make site` does all three).

import { cpSync, existsSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { oracleIndex } from '../web/oracle-index.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const WEB = join(ROOT, 'web');
const argOut = process.argv.indexOf('--out');
const OUT = resolve(argOut > 0 ? process.argv[argOut + 1] : join(WEB, 'dist'));

function fail(message) {
  console.error(`error: ${message}`);
  process.exit(1);
}

const PKG = join(ROOT, 'pkg');
const THREE = join(WEB, 'node_modules', 'three');
if (!existsSync(join(PKG, 'grasp_bandit_bg.wasm'))) fail('pkg/ has no wasm package: run scripts/build-pkg.sh (or `make site`)');
if (!existsSync(join(THREE, 'package.json'))) fail('web/node_modules has no three.js: run `npm ci` in web/ (or `make site`)');

// Bare specifiers of the page's import map (web/index.html) -> files of the three package.
const importMap = JSON.parse(readFileSync(join(WEB, 'index.html'), 'utf8').match(/<script type="importmap">([\s\S]*?)<\/script>/)[1]).imports;
const resolveBare = (spec) => {
  for (const [key, target] of Object.entries(importMap)) {
    const file = key.endsWith('/') && spec.startsWith(key) ? target + spec.slice(key.length) : key === spec ? target : null;
    if (file) return join(WEB, file);
  }
  return null;
};

// Every file of three.js reachable from the page's modules, following static and dynamic imports.
const importRe = /(?:import|export)\s[^'"]*?from\s*['"]([^'"]+)['"]|import\s*\(\s*['"]([^'"]+)['"]\s*\)|import\s*['"]([^'"]+)['"]/g;
const needed = new Set();
function walk(file) {
  const text = readFileSync(file, 'utf8');
  for (const m of text.matchAll(importRe)) {
    const spec = m[1] || m[2] || m[3];
    const target = spec.startsWith('.') ? resolve(dirname(file), spec) : resolveBare(spec);
    if (!target || !target.startsWith(THREE) || needed.has(target)) continue;
    if (!existsSync(target)) fail(`${relative(ROOT, file)} imports ${spec}, which is not in web/node_modules`);
    needed.add(target);
    walk(target);
  }
}
// The page's modules sit in one folder per view or concern (web/src/learn/, worker/, ...).
for (const f of readdirSync(join(WEB, 'src'), { recursive: true })) if (f.endsWith('.js')) walk(join(WEB, 'src', f));
for (const target of Object.values(importMap)) if (!target.endsWith('/')) needed.add(join(WEB, target));

rmSync(OUT, { recursive: true, force: true });
mkdirSync(OUT, { recursive: true });
for (const f of ['index.html', 'style.css', 'src']) cpSync(join(WEB, f), join(OUT, f), { recursive: true });
mkdirSync(join(OUT, 'pkg'));
for (const f of readdirSync(PKG)) if (/\.(js|mjs|wasm|d\.ts|json)$/.test(f)) cpSync(join(PKG, f), join(OUT, 'pkg', f));
for (const file of needed) cpSync(file, join(OUT, relative(WEB, file)));
cpSync(join(THREE, 'LICENSE'), join(OUT, 'node_modules', 'three', 'LICENSE'));
const ORACLE = join(ROOT, 'data', 'oracle');
let index;
try {
  index = oracleIndex(ORACLE);
} catch (e) {
  fail(`the oracle maps cannot be listed: ${e.message}`);
}
mkdirSync(join(OUT, 'data', 'oracle'), { recursive: true });
for (const { file } of index.maps) cpSync(join(ORACLE, file), join(OUT, 'data', 'oracle', file));
writeFileSync(join(OUT, 'data', 'oracle-maps.json'), JSON.stringify(index));
// GitHub Pages runs Jekyll by default, which would drop folders it does not know; this turns it off.
writeFileSync(join(OUT, '.nojekyll'), '');
console.log(`site written to ${relative(process.cwd(), OUT) || '.'}: ${needed.size} three.js files, ${index.maps.length} oracle maps; serve the folder as it is`);
