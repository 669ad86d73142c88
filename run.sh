#!/usr/bin/env bash
# underact quick start.
#   ./run.sh main   set up, build (Release) and run the main job
#   ./run.sh test   set up, build and run the whole test suite
set -euo pipefail
cd "$(dirname "$0")"
job=${1:-main}
build=${UNDERACT_BUILD_DIR:-build}

# Set-up: install the Debian packages of debian-packages.txt that are missing.
mapfile -t pkgs < <(grep -vE '^\s*(#|$)' debian-packages.txt)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "underact needs these Debian packages; install them with:" >&2
    echo "  sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

# Ninja, unless the build folder was configured with another generator before.
generator=(-G Ninja)
[[ -f "$build/CMakeCache.txt" ]] && generator=()
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"

case "$job" in
  main)
    # The paper's simulations: Tables 3 and 4, the PID comparisons and Figures 3-9.
    "$build/runtime/underact" reproduce --out out
    echo "The report is in out/report.md (figures in out/figures/, numbers in out/summary.json)."
    ;;
  test)
    ctest --no-tests=error --test-dir "$build" --output-on-failure -j "$(nproc)"
    ;;
  *)
    echo "usage: ./run.sh main|test" >&2
    exit 2
    ;;
esac
