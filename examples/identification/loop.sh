#!/usr/bin/env bash
# The identification loop closed in simulation (docs/identification.md, "The figure"): an
# exciting run of uarm2 (underact excite), run on a plant 1.3 times the spec with the U-ARM's
# friction (EJ1's) and its 1 mrad encoder (underact simulate; the positions then quantised to
# whole counts and the velocities dropped, as the encoder gives them), identified from that log
# (underact identify --cutoff 8 --min-speed 0.2) and drawn against the plant's base parameters
# (--figure, --truth). docs/figures/identification.png is its figure.
#   examples/identification/loop.sh [UNDERACT [OUT]]
# UNDERACT: the underact program (default: build/runtime/underact); OUT: the folder of the runs
# (default: runs/identification). Needs gnuplot and awk; about a minute.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
underact=${1:-$root/build/runtime/underact}
out=${2:-runs/identification}
mkdir -p "$out"

# 1. The exciting run: a scenario of Fourier series (10 s).
"$underact" excite --robot "$root/robots/uarm2.yaml" --out "$out/excite.yaml" --duration 10

# 2. The plant: 1.3 times the spec's masses and inertias, the U-ARM's friction and encoder.
cat "$out/excite.yaml" - > "$out/excite-plant.yaml" <<'PLANT'
delta: 1.3
delta_on: plant
torque_limit: 10.0
friction:
  - {viscous: 0.05, coulomb: 0.15, static: 0.3, stribeck_rad_s: 0.02}
  - {viscous: 0.002, coulomb: 0.005}
friction_smoothing_rad_s: 0.001
measurement: {counts_per_rev: 6283}
PLANT
# (its summary, also in run/summary.json, not printed; its "did not converge" is the summary's
# verdict, the passive joint never braked: identify needs only the log)
"$underact" simulate "$out/excite-plant.yaml" --out "$out/run" > /dev/null

# The log as the encoders give it: q1 and q2 rounded to whole counts (2 pi / 6283 rad), the
# qdot_ columns dropped (identify differentiates the positions).
awk -F, -v OFS=, 'BEGIN { count = 2 * atan2(0, -1) / 6283 }
  NR == 1 { for (c = 1; c <= NF; ++c) { name[c] = $c; keep[c] = $c !~ /^qdot_/ } }
  {
    line = ""
    for (c = 1; c <= NF; ++c) {
      if (!keep[c]) continue
      v = $c
      if (NR > 1 && (name[c] == "q1" || name[c] == "q2")) {
        n = v / count; n = n < 0 ? -int(-n + 0.5) : int(n + 0.5); v = sprintf("%.17g", n * count)
      }
      line = line (line == "" ? "" : OFS) v
    }
    print line
  }' "$out/run/trajectory.csv" > "$out/encoder.csv"

# 3. Identify, and draw the torques and the base parameters against the plant's.
"$underact" identify --robot "$root/robots/uarm2.yaml" --log "$out/encoder.csv" \
  --cutoff 8 --min-speed 0.2 --out "$out/uarm2-identified.yaml" \
  --figure "$out/identification.png" --truth "$here/uarm2-plant.yaml"
