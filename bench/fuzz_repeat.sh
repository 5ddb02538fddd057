#!/usr/bin/env bash
# Whether a fuzz campaign from a fixed -seed repeats (docs/TESTING.md, "The same inputs every
# run"): the volume target run N times as libFuzzer runs it by default (address randomisation on,
# CMP tracing on, the scratch file named by the pid) and N times as Testing/Fuzz/run_fuzz.py runs
# it in ctest (setarch -R, -use_cmp=0 -reload=0, one fixed scratch name), on the seeds the ctest
# fixture wrote, with the same sanitizer options. Not a test: it writes
# bench/results/fuzz-repeat.md with every run's final coverage line.
#   MEDVIS_BUILD_DIR=<build> bench/fuzz_repeat.sh [runs per campaign (20000)] [campaigns (3)]
# Needs the fuzz targets and seeds: ctest -R 'MedVis.Fuzz.(Build|VolumeCorpus)' first.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
runs=${1:-20000}
campaigns=${2:-3}
fuzzer="$build/fuzz/volume_fuzz"
seeds="$build/Testing/Temporary/fuzz/volume-seeds"
[ -x "$fuzzer" ] && [ -d "$seeds" ] || {
  echo "fuzz_repeat: no $fuzzer or $seeds (ctest -R 'MedVis.Fuzz.(Build|VolumeCorpus)')" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work" /dev/shm/medvis-fuzz-repeat' EXIT
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0:handle_abort=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
out="$here/bench/results/fuzz-repeat.md"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
# One campaign: its INITED line (the seeds alone) and its DONE line, cov and ft only.
campaign() { # mode index
  local corpus="$work/$1-$2"
  mkdir -p "$corpus"
  local cmd=("$fuzzer" -rss_limit_mb=2048 -timeout=30 -runs="$runs" -seed=1 "$corpus" "$seeds")
  if [ "$1" = ctest ]; then
    cmd=(setarch -R "${cmd[@]}" -use_cmp=0 -reload=0)
    MEDVIS_FUZZ_SCRATCH=/dev/shm/medvis-fuzz-repeat "${cmd[@]}" > "$corpus.log" 2>&1
  else
    "${cmd[@]}" > "$corpus.log" 2>&1
  fi
  local inited done_
  inited=$(grep -m1 -o 'INITED cov: [0-9]* ft: [0-9]*' "$corpus.log")
  done_=$(grep -o 'DONE *cov: [0-9]* ft: [0-9]*' "$corpus.log" | tr -s ' ')
  echo "| $1 | $2 | ${inited#INITED } | ${done_#DONE } | $(ls "$corpus" | wc -l) |"
}
rows=()
for mode in default ctest; do
  for i in $(seq 1 "$campaigns"); do
    rows+=("$(campaign "$mode" "$i")")
  done
done
{
  echo "# Does a fuzz campaign from a fixed seed repeat? (volume_fuzz)"
  echo
  echo "Written by bench/fuzz_repeat.sh (do not edit by hand): $campaigns campaigns of $runs runs from -seed=1 on the ctest seeds,"
  echo "first as libFuzzer runs by default (address randomisation on, CMP tracing on, the scratch file named by the pid),"
  echo "then as Testing/Fuzz/run_fuzz.py runs them in ctest (setarch -R, -use_cmp=0 -reload=0, one fixed scratch name)."
  echo "Load average before $load_before, after $(cut -d' ' -f1-3 /proc/loadavg)."
  echo
  echo "| configuration | campaign | after the seeds alone (INITED) | after $runs runs (DONE) | corpus inputs |"
  echo "|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  for mode in default ctest; do
    n=$(printf '%s\n' "${rows[@]}" | grep "^| $mode |" | cut -d'|' -f4- | sort -u | wc -l)
    if [ "$n" -eq 1 ]; then
      echo "- $mode: every campaign ended the same."
    else
      echo "- $mode: $n different endings of $campaigns campaigns."
    fi
  done
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
