#!/usr/bin/env bash
# The mapper's counters of two builds on the same random soak (a benchmark, not a test): runs
# MedVisSoak (bench/soak.cxx) in each build tree with the same seed and frame count, headless,
# and puts the figures that must not depend on timing side by side: frames drawn, shader builds,
# volume / TF / plane uploads, brick grids, GL object counts, GPU bytes, pixels checked, errors.
# For a change that must not change what the mapper does (a refactor).
#   bench/compare_counters.sh OLD_BUILD NEW_BUILD [frames (1500)] [seed (7)]
# Writes bench/results/compare_counters.md (or OUT) and exits 1 when a figure differs.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
old=$(cd "$1" && pwd)
new=$(cd "$2" && pwd)
frames=${3:-1500}
seed=${4:-7}
out=${OUT:-$here/bench/results/compare_counters.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for label in old new; do
  build=$old
  [[ $label == new ]] && build=$new
  cmake --build "$build" --target MedVisSoak >/dev/null
  env -u DISPLAY "$build/bin/MedVisSoak" --frames "$frames" --seed "$seed" \
    --report "$work/$label.md" >"$work/$label.log" 2>&1
done
/usr/bin/python3 - "$work/old.md" "$work/new.md" "$out" "$old" "$new" "$frames" "$seed" <<'PY'
import re, sys
old_md, new_md, out, old_build, new_build, frames, seed = sys.argv[1:8]
# Rows whose value depends on timing or on the machine's memory state are left out.
TIMED = re.compile(r"time|RSS|wall", re.I)
def rows(path):
    found = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 2 and cells[0] and not set(cells[0]) <= set("-") and cells[0] not in (
                "change", "figure", "frame") and not TIMED.search(cells[0]):
            if re.fullmatch(r"\d+", cells[0]):  # the RSS-over-the-run table's frame numbers
                continue
            value = cells[1]
            if re.search(r"\bms\b", value):  # "count / median time": the count only (the
                value = value.split(" / ")[0] + " (time left out)"  # driver's shader cache)
            found[cells[0]] = value
    return found
a, b = rows(old_md), rows(new_md)
lines = ["# The mapper's counters: old against new build, one soak", "",
         f"Made by `bench/compare_counters.sh` (old `{old_build}`, new `{new_build}`): MedVisSoak "
         f"--frames {frames} --seed {seed}, the same random changes in both builds; rows that "
         "depend on timing or memory are left out.", "",
         "| figure | old | new | same |", "|---|---|---|---|"]
differ = 0
for key in list(a) + [k for k in b if k not in a]:
    same = a.get(key) == b.get(key)
    differ += 0 if same else 1
    lines.append(f"| {key} | {a.get(key, '-')} | {b.get(key, '-')} | {'yes' if same else '**NO**'} |")
lines += ["", f"{len(a)} figures, {differ} differ."]
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
sys.exit(1 if differ or not a else 0)
PY
