#!/usr/bin/env bash
# A longer fuzzing campaign than the ctest budget (docs/TESTING.md, "Fuzzing"), set up exactly as
# the MedVis.Fuzz.* tests: the targets built with clang against a MedVis build tree, seeds written
# from ../shared/data or the phantom (never into the repository), leak detection on, UBSan fatal.
# The corpus folder is kept between runs, so a campaign resumes where the last one stopped.
#   MEDVIS_BUILD_DIR=<build> bench/fuzz.sh dicom|volume [seconds]      (default 600 s)
# Exit status != 0 on a finding; its input is in <build>/Testing/Temporary/fuzz-campaign/<target>/artifacts.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
target=${1:?usage: bench/fuzz.sh dicom|volume [seconds]}
seconds=${2:-600}
data=${MEDVIS_DICOM_DATA:-$here/../shared/data}
python=/usr/bin/python3
case "$target" in dicom|volume) ;; *) echo "error: unknown target $target (dicom or volume)" >&2; exit 2;; esac
cmake -DSOURCE_DIR="$here" -DBINARY_DIR="$build/fuzz" -DMEDVIS_DIR="$build/lib/cmake/MedVis" \
  -DGENERATOR=Ninja -P "$here/Testing/Fuzz/build_fuzzers.cmake"
work="$build/Testing/Temporary/fuzz-campaign/$target"
mkdir -p "$work/corpus" "$work/artifacts"
if [ "$target" = dicom ]; then
  "$python" "$here/Testing/Fuzz/make_fuzz_corpus.py" dicom "$data" "$work/seeds"
else
  PYTHONPATH="$build/lib/python3/dist-packages" \
    "$python" "$here/Testing/Fuzz/make_fuzz_corpus.py" volume "$work/seeds"
fi
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0:handle_abort=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ] && export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
exec "$build/fuzz/${target}_fuzz" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=30 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "$work/seeds"
