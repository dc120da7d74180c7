// A tiny static server for the demo: serves web/ at /, the wasm package (pkg/) at /pkg/, the oracle maps
// (data/oracle/) at /data/oracle/ and their list (web/oracle-index.mjs, made from the folder on every request)
// at /data/oracle-maps.json, on 127.0.0.1.
// Usage: node web/serve.mjs [--port 8080] [--pkg DIR] [--oracle DIR]   (or PORT=8080; --pkg serves /pkg/ and
// --oracle /data/oracle/ from another folder). No dependencies, nothing but GET/HEAD.
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve, sep, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { oracleIndex } from "./oracle-index.mjs";

const webRoot = dirname(fileURLToPath(import.meta.url));
const argPkg = process.argv.indexOf("--pkg");
const pkgRoot = resolve(argPkg > 0 ? process.argv[argPkg + 1] : resolve(webRoot, "..", "pkg"));
const argOracle = process.argv.indexOf("--oracle");
const oracleRoot = resolve(argOracle > 0 ? process.argv[argOracle + 1] : resolve(webRoot, "..", "data", "oracle"));
const argPort = process.argv.indexOf("--port");
const port = Number(argPort > 0 ? process.argv[argPort + 1] : process.env.PORT ?? 8080);
if (!Number.isInteger(port) || port < 0 || port > 65535) {
  console.error(`error: port must be an integer in 0..65535, got ${argPort > 0 ? process.argv[argPort + 1] : process.env.PORT}`);
  process.exit(2);
}

const types = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".ts": "text/plain; charset=utf-8",
  ".gz": "application/gzip",
};

/** Maps a URL path to a file under root, refusing anything that escapes it. */
function inside(root, urlPath) {
  const file = normalize(join(root, urlPath));
  return file === root || file.startsWith(root + sep) ? file : null;
}

const server = createServer(async (req, res) => {
  if (req.method !== "GET" && req.method !== "HEAD") {
    res.writeHead(405, { allow: "GET, HEAD" }).end();
    return;
  }
  let urlPath;
  try {
    urlPath = decodeURIComponent(new URL(req.url, "http://localhost").pathname);
  } catch {
    res.writeHead(400).end("bad request");
    return;
  }
  if (urlPath === "/data/oracle-maps.json") {
    let body;
    try {
      body = JSON.stringify(oracleIndex(oracleRoot));
    } catch (e) {
      res.writeHead(500, { "content-type": "text/plain" }).end(`the oracle maps cannot be listed: ${e.message}`);
      return;
    }
    res.writeHead(200, { "content-type": types[".json"], "cache-control": "no-cache" });
    res.end(req.method === "HEAD" ? undefined : body);
    return;
  }
  const file = urlPath.startsWith("/pkg/")
    ? inside(pkgRoot, urlPath.slice(4))
    : urlPath.startsWith("/data/oracle/")
      ? inside(oracleRoot, urlPath.slice("/data/oracle".length))
      : inside(webRoot, urlPath);
  if (!file) {
    res.writeHead(403).end("forbidden");
    return;
  }
  try {
    let path = file;
    if ((await stat(path)).isDirectory()) path = join(path, "index.html");
    const body = await readFile(path);
    res.writeHead(200, { "content-type": types[extname(path)] ?? "application/octet-stream", "cache-control": "no-cache" });
    res.end(req.method === "HEAD" ? undefined : body);
  } catch {
    const hint = urlPath.startsWith("/pkg/") ? " (the wasm package is built by `make demo`)" : "";
    res.writeHead(404, { "content-type": "text/plain" }).end(`not found${hint}`);
  }
});

server.listen(port, "127.0.0.1", () => {
  console.log(`grasp-bandit demo: http://127.0.0.1:${server.address().port}/  (Ctrl-C to stop)`);
});
