#!/usr/bin/env bash
# Runs the whole test suite N times in a row, exactly as scripts/test.sh runs it (DISPLAY unset,
# ctest -j$(nproc)), and writes bench/results/flakes.md and flakes.csv: every run's wall time and
# failures, failures per test, and each test's slowest time against its timeout.
#
#   scripts/soak-tests.sh N [--busy K] [--append] [--out DIR] [-- ctest args...]
#
# --busy K   the last K runs with one CPU-bound process beside the suite (a busy loop: CI shares
#            its machine with other work)
# --append   add these runs to the ones already in flakes.csv instead of starting afresh
# The build is brought up to date once (scripts/build.sh), before the first run.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh" >/dev/null
exec /usr/bin/python3 "$here/scripts/soak_tests.py" --build "${MEDVIS_BUILD_DIR:-$here/build}" "$@"
