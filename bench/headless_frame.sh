#!/usr/bin/env bash
# EGL (DISPLAY unset) against Xvfb (xvfb-run), the composite head scene, same sizes, alternated
# ROUNDS times so that the load of a shared machine hits both alike. Results are appended to
# bench/results/headless-frame.txt.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
rounds=${ROUNDS:-3}
frames=${FRAMES:-10}
out="$here/bench/results/headless-frame.txt"
export PYTHONPATH="$build/lib/python3/dist-packages"
{
  echo "# $(date -u +%FT%TZ) $(nproc) cores, $rounds rounds x $frames frames"
  for round in $(seq "$rounds"); do
    for size in 300 812; do
      env -u DISPLAY /usr/bin/python3 "$here/bench/headless_frame.py" "$frames" "$size" ||
        echo "EGL run failed (exit $?)"
      xvfb-run -a -s '-noreset -screen 0 1280x1024x24' \
        /usr/bin/python3 "$here/bench/headless_frame.py" "$frames" "$size" ||
        echo "Xvfb run failed (exit $?)"
    done
  done
} | tee -a "$out"
