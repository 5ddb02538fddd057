#!/usr/bin/env bash
# Mutation testing: plants each deliberate bug of scripts/mutants/*.patch, one at a time, in a
# scratch copy of the source tree, builds it incrementally and runs the tests that must catch it.
# A mutant is KILLED when at least one of its tests fails, SURVIVED when they all pass.
#
#   scripts/mutate.sh [-j N] [-o REPORT.md] [MUTANT ...]     (default: every patch, REPORT =
#                                                             bench/results/mutation.md)
#
# Each patch is a unified diff with a header of three lines:
#   Mutant: <short name>
#   What:   <the bug, in words>
#   Tests:  <ctest -R regex of the tests that must catch it>
#
# The working tree is never modified. The scratch copy lives in $MEDVIS_MUTATE_DIR (default
# build-mutate/ in the repository, ignored by git): src/ (a copy of the tracked and untracked,
# not ignored files, made into a git repository of its own so that patches apply and revert with
# git) and src/build/ (its own build folder, so that the tree's build/ is never disturbed). The pristine copy is
# built and its tests run first: a test that already fails there proves nothing, and the script
# stops. After each mutant (and on any exit, Ctrl-C included) the copy is restored with
# `git checkout`, which also gives the restored files a new mtime so that the next build
# recompiles them. Tests run with DISPLAY unset (EGL), one ctest -R per mutant.
#
# Exit status: 0 when every mutant was killed, 1 when one survived or failed to build, 2 on a
# setup error.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
work=${MEDVIS_MUTATE_DIR:-$here/build-mutate}
jobs=2
report="$here/bench/results/mutation.md"
selected=()
while [ $# -gt 0 ]; do
  case "$1" in
    -j) jobs=$2; shift 2 ;;
    -o) report=$2; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    *) selected+=("$1"); shift ;;
  esac
done

export CCACHE_DIR=${CCACHE_DIR:-/work/.ccache} CCACHE_BASEDIR=${CCACHE_BASEDIR:-/work} \
  CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
src="$work/src"
# The real data the tests read (skipped when missing), as the normal build finds it.
data=${MEDVIS_DATA_DIR:-$(cd "$here/.." && pwd)/shared/data}
# The build folder sits inside the copy as build/ does in the tree, so that ccache (with
# CCACHE_BASEDIR) sees the same relative paths and reuses the normal build's objects.
build="$src/build"
logs="$work/logs"
mkdir -p "$src" "$logs"

patches=()
if [ ${#selected[@]} -eq 0 ]; then
  patches=("$here"/scripts/mutants/*.patch)
else
  for m in "${selected[@]}"; do
    p=$(ls "$here"/scripts/mutants/*"$m"*.patch 2>/dev/null | head -1 || true)
    [ -n "$p" ] || { echo "mutate.sh: no patch matches '$m'" >&2; exit 2; }
    patches+=("$p")
  done
fi
field() { sed -n "s/^$2: *//p" "$1" | head -1; }

# ---- Scratch copy: the working tree's files, as a git repository of its own -------------------
sync_copy() {
  # Copies only what differs by content (a copied file gets a fresh mtime, so it is rebuilt;
  # unchanged files keep theirs) and removes what the tree no longer has.
  (cd "$here" && git ls-files -co --exclude-standard -z) > "$work/files.list"
  /usr/bin/python3 - "$here" "$src" "$work/files.list" <<'PY'
import filecmp, os, shutil, subprocess, sys
here, src, listing = sys.argv[1:4]
files = [f for f in open(listing, "rb").read().decode().split("\0") if f]
for f in files:
    a, b = os.path.join(here, f), os.path.join(src, f)
    if os.path.islink(a) or not os.path.isfile(a):
        continue
    if not os.path.isfile(b) or not filecmp.cmp(a, b, shallow=False):
        os.makedirs(os.path.dirname(b), exist_ok=True)
        shutil.copyfile(a, b)
        shutil.copymode(a, b)
if os.path.isdir(os.path.join(src, ".git")):
    keep = set(files)
    old = subprocess.run(["git", "ls-files", "-z"], cwd=src, capture_output=True, check=True)
    for f in old.stdout.decode().split("\0"):
        if f and f not in keep and os.path.isfile(os.path.join(src, f)):
            os.remove(os.path.join(src, f))
PY
  (
    cd "$src"
    [ -d .git ] || git init -q
    git add -A
    git -c user.name=mutate -c user.email=mutate@localhost commit -q --allow-empty \
      -m "pristine copy of $(cd "$here" && git rev-parse --short HEAD) + working changes"
  )
}

restore() {
  # Back to the pristine copy whatever state a mutant left it in.
  if [ -d "$src/.git" ]; then
    (cd "$src" && git checkout -q -- . && git clean -qfd) || true
  fi
}
trap 'restore' EXIT
trap 'echo "mutate.sh: interrupted, restoring the scratch copy" >&2; restore; exit 130' INT TERM

build_copy() {
  if [ ! -f "$build/build.ninja" ]; then
    cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DPython3_EXECUTABLE=/usr/bin/python3 -DMEDVIS_DATA_DIR="$data" \
      -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache >"$1" 2>&1 || return 1
  fi
  nice -n 10 cmake --build "$build" --parallel "$jobs" >>"$1" 2>&1
}

# Runs ctest -R "$1" (DISPLAY unset) into the log "$2"; returns 0 when every test passed.
run_tests() {
  local regex=$1 log=$2
  local status=0
  (cd "$build" && env -u DISPLAY ctest -R "$regex" --output-on-failure --timeout 600) >"$log" 2>&1 ||
    status=$?
  return $status
}
failed_tests() {
  # Names ctest lists after "The following tests FAILED:".
  sed -n '/The following tests FAILED:/,$p' "$1" | sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) .*/\1/p' |
    paste -sd, - || true
}
count_tests() {
  sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\2/p' "$1" | tail -1
}

started=$(date +%s)
# What is tested, recorded before anything is written (the report itself is in the tree).
revision=$(cd "$here" && git rev-parse --short HEAD)
exclude=()
case "$report" in "$here"/*) exclude=(":(exclude)${report#"$here"/}") ;; esac
if ! (cd "$here" && git diff --quiet HEAD -- . "${exclude[@]}"); then
  revision="$revision plus uncommitted changes"
fi
echo "== scratch copy in $src"
sync_copy
restore

# ---- The pristine copy must build and pass every test the mutants use --------------------------
for p in "${patches[@]}"; do
  [ -n "$(field "$p" Tests)" ] || { echo "mutate.sh: $p has no 'Tests:' line" >&2; exit 2; }
done
echo "== building the pristine copy"
if ! build_copy "$logs/pristine-build.log"; then
  echo "mutate.sh: the pristine copy does not build, see $logs/pristine-build.log" >&2
  exit 2
fi
# The union of the mutants' tests, by name (one regex of many groups would exceed what CMake's
# regular expressions allow).
names=$(for p in "${patches[@]}"; do
    (cd "$build" && ctest -N -R "$(field "$p" Tests)") | sed -n 's/^ *Test *#[0-9]*: *//p'
  done | sort -u)
[ -n "$names" ] || { echo "mutate.sh: the mutants' regexes match no test" >&2; exit 2; }
all_regex="^($(echo "$names" | sed 's/[.]/\\./g' | paste -sd'|' -))\$"
echo "== running the mutants' $(echo "$names" | wc -l) tests on the pristine copy"
t0=$(date +%s)
if ! run_tests "$all_regex" "$logs/pristine-tests.log"; then
  echo "mutate.sh: tests fail without any mutant: $(failed_tests "$logs/pristine-tests.log")" >&2
  echo "see $logs/pristine-tests.log" >&2
  exit 2
fi
pristine_count=$(count_tests "$logs/pristine-tests.log")
pristine_s=$(( $(date +%s) - t0 ))
if [ "${pristine_count:-0}" -ne "$(echo "$names" | wc -l)" ]; then
  echo "mutate.sh: ran ${pristine_count:-0} tests, expected $(echo "$names" | wc -l)" >&2
  exit 2
fi
skipped=$(sed -n 's/^ *[0-9]*\/[0-9]* Test *#[0-9]*: \([^ ]*\) .*Not Run.*/\1/p; s/^ *[0-9]*\/[0-9]* Test *#[0-9]*: \([^ ]*\) .*Skipped.*/\1/p' \
  "$logs/pristine-tests.log" | paste -sd, -)
echo "   $pristine_count tests pass (${pristine_s} s)${skipped:+; skipped: $skipped}"

# ---- One mutant at a time ----------------------------------------------------------------------
rows=()
killed=0
survived=0
broken=0
for p in "${patches[@]}"; do
  id=$(basename "$p" .patch)
  name=$(field "$p" Mutant)
  what=$(field "$p" What)
  regex=$(field "$p" Tests)
  file=$(sed -n 's|^+++ b/||p' "$p" | paste -sd, -)
  cell=${regex//|/\\|}
  echo "== $id: $what"
  restore
  if ! (cd "$src" && git apply --whitespace=nowarn "$p"); then
    echo "   patch does not apply"
    rows+=("| $id | \`$file\` | $what | \`$cell\` | - | NOT APPLIED | - | - |")
    broken=$((broken + 1))
    continue
  fi
  if (cd "$src" && git diff --quiet); then
    echo "   patch changed nothing"
    rows+=("| $id | \`$file\` | $what | \`$cell\` | - | NOT APPLIED | - | - |")
    broken=$((broken + 1))
    continue
  fi
  t0=$(date +%s)
  if ! build_copy "$logs/$id-build.log"; then
    echo "   does not build (see $logs/$id-build.log)"
    rows+=("| $id | \`$file\` | $what | \`$cell\` | - | BUILD FAILED | - | - |")
    broken=$((broken + 1))
    restore
    continue
  fi
  build_s=$(( $(date +%s) - t0 ))
  t0=$(date +%s)
  if run_tests "$regex" "$logs/$id-tests.log"; then
    if [ "$(count_tests "$logs/$id-tests.log")" -gt 0 ] 2>/dev/null; then
      result="SURVIVED"
      failed="-"
      survived=$((survived + 1))
    else
      result="ERROR (no test ran)"
      failed="-"
      broken=$((broken + 1))
    fi
  else
    failed=$(failed_tests "$logs/$id-tests.log")
    if [ -z "$failed" ]; then
      result="ERROR (ctest)"
      failed="see log"
      broken=$((broken + 1))
    else
      result="killed"
      killed=$((killed + 1))
    fi
  fi
  test_s=$(( $(date +%s) - t0 ))
  ran=$(count_tests "$logs/$id-tests.log")
  echo "   $result: ${failed} (of ${ran:-?} tests; build ${build_s} s, tests ${test_s} s)"
  rows+=("| $id | \`$file\` | $what | \`$cell\` | ${ran:-?} | **$result** | ${failed//,/, } | ${build_s} + ${test_s} |")
  restore
done

# ---- Report ------------------------------------------------------------------------------------
total=${#patches[@]}
{
  echo "# Mutation testing"
  echo
  echo "Written by \`scripts/mutate.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC') from"
  echo "\`$revision\`"
  echo "($(uname -m), $(nproc) cores, tests with DISPLAY unset through EGL, Mesa llvmpipe)."
  echo "Each mutant (scripts/mutants/*.patch) is applied alone to a scratch copy, built"
  echo "incrementally and checked with its tests (\`ctest -R\`); it is *killed* when one of them fails."
  echo "Before any mutant the pristine copy passed the union of these tests, $pristine_count of them"
  echo "(${pristine_s} s${skipped:+; skipped for want of data: $skipped})."
  echo
  echo "**$killed of $total killed**, $survived survived, $broken not applied / not built / no test run."
  echo "Whole run: $(( $(date +%s) - started )) s on a machine shared with other builds (times are wall clock)."
  echo
  echo "| mutant | file | bug | tests (ctest -R) | tests run | result | failing tests | build + test s |"
  echo "|---|---|---|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} > "$report"
echo "== $killed of $total killed, $survived survived, $broken broken; report: $report"
[ "$survived" -eq 0 ] && [ "$broken" -eq 0 ]
