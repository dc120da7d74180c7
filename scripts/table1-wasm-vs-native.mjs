// Runs Table 1 in the npm package (evaluateObject per object, wasm under Node) and with the native CLI
// (`grasp-bandit table1 --json`), and reports which objects' rows are not identical. Exit code 1 if any.
// Usage: node scripts/table1-wasm-vs-native.mjs [--seed 1] [--objects a,b]
//   needs pkg/ (`make pkg`) and target/release/grasp-bandit (`cargo build --release --features cli`).
import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";

const root = fileURLToPath(new URL("..", import.meta.url));
const { values } = parseArgs({ options: { seed: { type: "string", default: "1" }, objects: { type: "string" } } });
if (!/^[0-9]+$/.test(values.seed) || !Number.isSafeInteger(Number(values.seed))) {
  console.error(`--seed must be a whole number from 0 to 2^53 - 1, got ${JSON.stringify(values.seed)}`);
  process.exit(2);
}
const cli = `${root}target/release/grasp-bandit`;
for (const [path, how] of [[`${root}pkg/node.mjs`, "make pkg"], [cli, "cargo build --release --features cli"]]) {
  if (!existsSync(path)) {
    console.error(`missing ${path}: run \`${how}\``);
    process.exit(2);
  }
}
const api = await import(`${root}pkg/node.mjs`);
const args = ["table1", "--seed", values.seed, "--json", ...(values.objects ? ["--objects", values.objects] : [])];
const t0 = performance.now();
let native;
try {
  native = JSON.parse(execFileSync(cli, args, { maxBuffer: 1 << 28, stdio: ["ignore", "pipe", "pipe"] }));
} catch (e) {
  // The CLI's own one-line message (unknown object id, ...), without a Node stack trace.
  console.error(String(e.stderr ?? e.message).trim());
  process.exit(2);
}
const t1 = performance.now();
const differing = [];
for (const row of native.objects) {
  const wasm = api.evaluateObject({ object: row.id, algorithm: "pcb", params: api.paperParams(), seed: Number(values.seed) });
  if (JSON.stringify(wasm) !== JSON.stringify(row)) differing.push(row.id);
}
const t2 = performance.now();
const n = native.objects.length;
console.log(`seed ${values.seed}: ${n - differing.length}/${n} Table 1 rows identical in wasm and native` +
  (differing.length ? `; differing: ${differing.join(", ")}` : ""));
console.log(`native (CLI, both cores) ${((t1 - t0) / 1000).toFixed(1)} s, wasm (one core) ${((t2 - t1) / 1000).toFixed(1)} s`);
process.exit(differing.length ? 1 : 0);
