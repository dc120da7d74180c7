# The two commands of the README. Both install what is missing (see scripts/setup.sh) and then run.
PORT ?= 8080

.PHONY: demo test site setup pkg wasm-size bench-wasm oracle

## Build the wasm package and serve the demo on http://127.0.0.1:$(PORT)/
demo:
	PORT=$(PORT) bash scripts/demo.sh

## Native, Node-wasm, headless-Chrome-wasm and JS tests; fails if a stage ran zero tests.
test:
	bash scripts/test.sh

## The demo as a static folder (web/dist/) for any static host, e.g. a GitHub Pages branch
site:
	bash scripts/site.sh

setup:
	bash scripts/setup.sh

## Regenerate the oracle maps of all 30 objects in data/oracle/ (900 arms x 8 trials each, all cores)
oracle:
	cargo run --release --features cli -- oracle --out-dir data/oracle --trials-per-arm 8 --seed 1

pkg:
	bash scripts/build-pkg.sh

wasm-size:
	bash scripts/wasm-size.sh

bench-wasm:
	bash scripts/setup.sh --wasm && bash scripts/build-pkg.sh && cargo build --release --features cli && node scripts/bench-wasm.mjs
