#!/usr/bin/env bash
# Installs what the build and the tests need, skipping what is already present:
#   the wasm32 target, wasm-bindgen-cli at exactly the Cargo.lock version, wasm-pack,
#   chromium + chromium-driver (browser tests only), the demo's packages (three.js), the JS test packages
#   (tests/js) and the bundler test's Vite (tests/bundler), each from its committed lockfile.
# Usage: scripts/setup.sh [--wasm] [--browser] [--web] [--js]   (no flag: everything; --js implies --web)
# Nothing here downloads binaries from GitHub: tools come from crates.io, Debian and npm.
source "$(dirname "$0")/lib.sh"

want_wasm=0 want_browser=0 want_web=0 want_js=0
[ $# -eq 0 ] && set -- --wasm --browser --web --js
for arg in "$@"; do
  case "$arg" in
    --wasm) want_wasm=1 ;;
    --browser) want_browser=1 ;;
    --web) want_web=1 ;;
    --js) want_js=1 want_web=1 ;;
    *) die "unknown option $arg" ;;
  esac
done

command -v cargo >/dev/null || die "cargo not found: install Rust with rustup first (https://rustup.rs)"
command -v node >/dev/null || die "node not found: Node 20 or newer is needed"
node_major="$(node -p 'process.versions.node.split(".")[0]')"
[ "$node_major" -ge 20 ] || die "Node $node_major found, Node 20 or newer is needed"

if [ $want_wasm -eq 1 ]; then
  if rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    say "wasm32-unknown-unknown target: present"
  else
    say "installing the wasm32-unknown-unknown target"
    rustup target add wasm32-unknown-unknown
  fi

  bindgen_version="$(wasm_bindgen_lock_version)"
  [ -n "$bindgen_version" ] || die "no wasm-bindgen entry in Cargo.lock"
  if [ "$(wasm-bindgen --version 2>/dev/null || true)" = "wasm-bindgen $bindgen_version" ]; then
    say "wasm-bindgen-cli $bindgen_version: present"
  else
    say "installing wasm-bindgen-cli $bindgen_version (the version in Cargo.lock; takes a few minutes)"
    cargo install wasm-bindgen-cli --version "$bindgen_version" --force
  fi

  if command -v wasm-pack >/dev/null; then
    say "wasm-pack: present ($(wasm-pack --version))"
  else
    say "installing wasm-pack (takes a few minutes)"
    cargo install wasm-pack --locked
  fi
fi

if [ $want_browser -eq 1 ]; then
  if [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; then
    say "chromium + chromedriver: present"
  else
    say "installing chromium and chromium-driver from Debian"
    as_root apt-get update
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver
  fi
fi

# npm ci from a committed lockfile; skipped when node_modules was installed from that very lockfile.
npm_install() {
  local dir="$1" stamp lock_sha
  stamp="$dir/node_modules/.lockfile-sha256"
  lock_sha="$(sha256sum "$dir/package-lock.json" | cut -d' ' -f1)"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$lock_sha" ]; then
    say "$dir node_modules: present"
  else
    say "installing $dir packages (npm ci)"
    # playwright-core never downloads a browser by itself; this makes sure no install script tries to.
    (cd "$dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
    echo "$lock_sha" > "$stamp"
  fi
}

# The demo page imports three.js from web/node_modules: without it the page cannot start.
[ $want_web -eq 1 ] && npm_install web
[ $want_js -eq 1 ] && npm_install tests/js
# tests/js/bundler.test.mjs builds a page with Vite from here.
[ $want_js -eq 1 ] && npm_install tests/bundler
exit 0
