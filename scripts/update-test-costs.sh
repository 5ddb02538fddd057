#!/usr/bin/env bash
# Copies the test times of the last full ctest run (build/Testing/Temporary/CTestCostData.txt,
# or $MEDVIS_BUILD_DIR's) into Testing/ctest-costs.txt, which scripts/test.sh seeds a fresh build
# tree with. Why: ctest -j starts the most costly tests first only when it knows their cost; a
# fresh clone (CI) knows none and starts them in declaration order, so a two-minute test that
# happens to start last (the ParaView plugin's build, the stress suite) runs alone at the end with
# one core idle. Run it after a full, quiet, passing run; commit the file it writes.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
data="$build/Testing/Temporary/CTestCostData.txt"
[ -f "$data" ] || { echo "update-test-costs: no $data (run the suite first)" >&2; exit 1; }
# The part before "---" (name, runs, seconds); the list of failed tests after it is left out.
awk '/^---/{exit} {print}' "$data" > "$here/Testing/ctest-costs.txt.new"
[ -s "$here/Testing/ctest-costs.txt.new" ] || { echo "update-test-costs: $data lists no test" >&2; rm -f "$here/Testing/ctest-costs.txt.new"; exit 1; }
echo "---" >> "$here/Testing/ctest-costs.txt.new"
mv "$here/Testing/ctest-costs.txt.new" "$here/Testing/ctest-costs.txt"
echo "update-test-costs: $(grep -c ' ' "$here/Testing/ctest-costs.txt") tests -> Testing/ctest-costs.txt"
