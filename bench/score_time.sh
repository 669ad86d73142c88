#!/bin/sh
# The full default robustness score of one joint-space scenario (docs/score.md, "Speed"): J1 under
# scores/realaigym-v2.yaml (6 criteria, 344 runs of 10 s at 1 kHz), timed on 1 thread and on
# every core, and the two score.json compared byte for byte.
#   bench/score_time.sh [BUILD_DIR] [SCENARIO]   (default: build, scenarios/J1.yaml)
set -eu
build=${1:-build}
scenario=${2:-scenarios/J1.yaml}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for threads in 1 0; do
  /usr/bin/time -f "threads ${threads} (0: every core): %e s wall, %U s user" \
    "$build/runtime/underact" score "$scenario" --out "$out/t$threads" --threads "$threads"
done
cmp "$out/t1/score.json" "$out/t0/score.json" && echo "score.json: byte-identical"
