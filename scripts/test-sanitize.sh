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
# Every test runs as in scripts/test.sh, with DISPLAY unset. Every sanitizer report, from any
# process (also from programs that tests start and whose output they swallow, and from tests
# that are expected to fail), is written to <build>/sanitizer-logs/; one report fails the run.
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
rm -f "$temporary"/LastTest-sanitize.log
# Like scripts/test.sh: every test with DISPLAY unset (the EGL window); the tests that need X
# start an Xvfb of their own (Testing/run_with_xvfb.py).
ASAN_OPTIONS=$(asan_options "$logs") env -u DISPLAY -u XAUTHORITY -u WAYLAND_DISPLAY \
  ctest --output-on-failure -j "$jobs" --timeout "$timeout" "$@" || status=1
cp "$temporary/LastTest.log" "$temporary/LastTest-sanitize.log"
done_at=$(date +%s)

echo
echo "sanitizer build: $((built - start)) s; tests: $((done_at - built)) s; timeouts x$multiplier"
reports=$(find "$logs" -type f | sort)
# Reports on stderr (UBSan; anything a runtime could not write to its log file).
inline=$(grep -n -E "runtime error:|ERROR: (AddressSanitizer|LeakSanitizer)|Sanitizer: failed to read suppressions" \
  "$temporary/LastTest-sanitize.log" || true)
if [ -n "$reports" ] || [ -n "$inline" ]; then
  echo "SANITIZER REPORTS:"
  for r in $reports; do
    echo "==== $r"
    cat "$r"
  done
  if [ -n "$inline" ]; then
    echo "==== in the test output ($temporary/LastTest-sanitize.log):"
    echo "$inline"
  fi
  status=1
else
  echo "sanitizer reports: none"
fi
exit $status
