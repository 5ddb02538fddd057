#!/usr/bin/env bash
# scripts/test.sh --sanitize: the test suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (g++, RelWithDebInfo: VTK's test driver traps floating-point exceptions unless NDEBUG) in its own
# folder, build-sanitize/ or $MEDVIS_SANITIZE_BUILD_DIR. Results: bench/results/sanitizers.md.
#
#   MEDVIS_TEST_TIMEOUT_MULTIPLIER  every test's TIMEOUT times this (default 4: llvmpipe and our
#                                   code run several times slower instrumented); no bound inside
#                                   a test changes.
#   CMAKE_BUILD_PARALLEL_LEVEL, CTEST_PARALLEL_LEVEL  jobs (default: nproc).
#   Other arguments go to ctest (e.g. -R Headless).
#
# Every test runs with DISPLAY unset (our EGL window), except the Qt viewer's (label `viewer`),
# which need X: they run in a second pass under xvfb-run. Every sanitizer report, from any
# process (also from programs that tests start and whose output they swallow, and from tests
# that are expected to fail), is written to <build>/sanitizer-logs/<pass>/; one report fails the run.
# Suppressions for findings in VTK, Mesa, DCMTK, Python or Qt: Testing/sanitizers/*.supp.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_SANITIZE_BUILD_DIR:-$here/build-sanitize}
multiplier=${MEDVIS_TEST_TIMEOUT_MULTIPLIER:-4}
supp="$here/Testing/sanitizers"
start=$(date +%s)

"$here/scripts/install-deps.sh"

flags="-fsanitize=address,undefined -fno-omit-frame-pointer"
# Every instrumented program and library also NEEDS Mesa's driver, so that it stays loaded to the
# end: Mesa dlcloses swrast_dri.so at eglTerminate, and the blocks its globals still pointed to
# then read as leaks with <unknown module> stacks (80 blocks, 6287 bytes, in one EGL test) that no
# suppression can name. Nothing else changes: the driver is loaded into these processes anyway.
link="-fsanitize=address,undefined"
# Its SONAME, libgallium_dri.so, names no file: a link of that name in the build folder, on the
# rpath, is the driver (the loader sees that Mesa's later dlopen of it is the same file).
mesa_driver="/usr/lib/$(gcc -print-multiarch)/dri/swrast_dri.so"
if [ -f "$mesa_driver" ]; then
  mkdir -p "$build/sanitizer-mesa"
  ln -sf "$mesa_driver" "$build/sanitizer-mesa/libgallium_dri.so"
  link="$link -Wl,--push-state,--no-as-needed,$mesa_driver,--pop-state -Wl,-rpath,$build/sanitizer-mesa"
fi
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# The tests' interpreter preloads the runtimes (our extension module is instrumented).
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ "${launcher[@]}" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link" \
  -DCMAKE_MODULE_LINKER_FLAGS="$link" \
  -DMEDVIS_PYTHON_EXECUTABLE="$supp/python3"
# Building runs no instrumented program, but the wrapper interpreter may run (FindPython).
cmake --build "$build" --parallel "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
built=$(date +%s)

# Scale the generated test timeouts (cmake rewrites these files when it reconfigures; the marker
# keeps a second run from scaling twice).
find "$build" -name CTestTestfile.cmake -print0 | xargs -0 perl -0777 -pi -e '
  unless (/^# medvis-sanitize: timeouts x/m) {
    s/(\bTIMEOUT ")([0-9.]+)"/$1 . ($2 * '"$multiplier"') . "\""/ge;
    $_ = "# medvis-sanitize: timeouts x'"$multiplier"'\n" . $_;
  }'

logs="$build/sanitizer-logs"
rm -rf "$logs"
mkdir -p "$logs"
export MEDVIS_SANITIZER_PRELOAD
MEDVIS_SANITIZER_PRELOAD="$(g++ -print-file-name=libasan.so) $(g++ -print-file-name=libubsan.so)"
# The downstream-project test configures a fresh CMake project: these make it instrumented too.
export CFLAGS="$flags" CXXFLAGS="$flags" LDFLAGS="$link"
mkdir -p "$logs/1-headless" "$logs/2-x" "$logs/3-viewer"
asan_options() { # <log folder>
  echo "detect_leaks=1:log_path=$1/asan:log_exe_name=1:check_initialization_order=1:suppressions=$supp/asan.supp"
}
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
# (With ASan in the process, GCC's UBSan ignores log_path and reports on stderr; halt_on_error
# makes every report a failed exit, and the ctest logs are searched for reports below.)
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"

cd "$build"
status=0
jobs=${CTEST_PARALLEL_LEVEL:-$(nproc)}
timeout=$((1500 * multiplier))
temporary=Testing/Temporary
rm -f "$temporary"/LastTest-sanitize-*.log
xvfb=(xvfb-run -a -s '-noreset -screen 0 1280x1024x24')
if ! command -v xvfb-run >/dev/null; then
  echo "test-sanitize: xvfb-run missing: tests that need X cannot run" >&2
  xvfb=(false)
  status=1
fi
# 1. Everything but the Qt viewer, DISPLAY unset.
headless_failed=0
ASAN_OPTIONS=$(asan_options "$logs/1-headless") \
  env -u DISPLAY ctest --output-on-failure -j "$jobs" --timeout "$timeout" -LE viewer "$@" ||
  headless_failed=1
cp "$temporary/LastTest.log" "$temporary/LastTest-sanitize-headless.log"
ran_headless=$(date +%s)
# 2. What failed without X, again under Xvfb: programs that only know the X window (still
#    instrumented). They are listed as needing X; a test that fails here too fails the run.
needs_x=""
if [ $headless_failed -ne 0 ]; then
  needs_x=$(sed 's/^[0-9]*://' "$temporary/LastTestsFailed.log" | tr '\n' ' ')
  ASAN_OPTIONS=$(asan_options "$logs/2-x") \
    "${xvfb[@]}" ctest --output-on-failure -j "$jobs" --timeout "$timeout" --rerun-failed ||
    status=1
  cp "$temporary/LastTest.log" "$temporary/LastTest-sanitize-x.log"
fi
ran_x=$(date +%s)
# 3. The Qt viewer's tests, under Xvfb.
ASAN_OPTIONS=$(asan_options "$logs/3-viewer") \
  "${xvfb[@]}" ctest --output-on-failure -j "$jobs" --timeout "$timeout" -L viewer "$@" || status=1
cp "$temporary/LastTest.log" "$temporary/LastTest-sanitize-viewer.log" 2>/dev/null || true
done_at=$(date +%s)

echo
echo "sanitizer build: $((built - start)) s; tests without X: $((ran_headless - built)) s;" \
  "failed ones again under Xvfb: $((ran_x - ran_headless)) s; viewer tests under Xvfb:" \
  "$((done_at - ran_x)) s; timeouts x$multiplier"
if [ -n "$needs_x" ]; then
  echo "failed with DISPLAY unset, rerun under Xvfb: $needs_x"
fi
# A program that only knows X, started in pass 1 without a display, dies in Xlib on the null
# Display* (e.g. SEGV in XSync from vtkXRenderWindowInteractor::Initialize). Such a report, from
# pass 1 only, with frame #0 or #1 in Xlib or a vtkX* class, is listed but not counted: that test
# failed there and ran again under Xvfb (pass 2), where any report counts.
no_display=()
reports=()
while IFS= read -r r; do
  [ -n "$r" ] || continue
  if [[ $r == "$logs/1-headless/"* ]] && grep -q "ERROR: AddressSanitizer: SEGV" "$r" &&
    grep -q -E "^ +#[01] 0x[0-9a-f]+ in (X[A-Z][A-Za-z]*|vtkX[A-Za-z]*::)" "$r"; then
    no_display+=("$r")
  else
    reports+=("$r")
  fi
done < <(find "$logs" -type f | sort)
for r in "${no_display[@]}"; do
  echo "no X display (pass 1; the test ran again under Xvfb): $r: $(grep -m1 -E '^ +#[01] .* in (X|vtkX)' "$r")"
done
# Reports on stderr (UBSan; anything a runtime could not write to its log file).
inline=$(grep -n -E "runtime error:|ERROR: (AddressSanitizer|LeakSanitizer)|Sanitizer: failed to read suppressions" \
  "$temporary"/LastTest-sanitize-*.log || true)
if [ ${#reports[@]} -gt 0 ] || [ -n "$inline" ]; then
  echo "SANITIZER REPORTS:"
  for r in "${reports[@]}"; do
    echo "==== $r"
    cat "$r"
  done
  if [ -n "$inline" ]; then
    echo "==== in the test output ($temporary/LastTest-sanitize-*.log):"
    echo "$inline"
  fi
  status=1
else
  echo "sanitizer reports: none"
fi
exit $status
