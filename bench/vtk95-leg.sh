#!/usr/bin/env bash
# Times the whole VTK 9.5 leg in one go (issue 18): `scripts/test.sh --vtk 9.5` from this tree,
# with the load average sampled every 15 s beside it, and writes bench/results/vtk95-leg.md
# (docs/TESTING.md quotes it): the total, the steps scripts/test-vtk95.sh prints (SDK, wheel,
# modules, tests), what was cached before the run (a cold SDK builds DCMTK, a cold wheel and
# build tree compile everything; ccache makes "cold" cheaper), the load in each step, and every
# test with its result and time. "Quiet" or "loaded" is the 1-min load at the start against the
# cores (during the run the leg itself takes both cores); the load during each step is printed
# beside it. The full log stays in build-vtk95/leg.log (not committed).
#   bench/vtk95-leg.sh [ctest arguments]
#   CMAKE_BUILD_PARALLEL_LEVEL, CTEST_PARALLEL_LEVEL  jobs (default 2 each: the CI machine's cores)
# Exit status: the leg's.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=$here/bench/results/vtk95-leg.md
log=$here/build-vtk95/leg.log
loads=$here/build-vtk95/leg-load.txt
sdk=${MEDVIS_VTK95_SDK:-$here/build-vtk95/sdk}
build=${MEDVIS_VTK95_BUILD_DIR:-$here/build-vtk95/build}
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
export CTEST_PARALLEL_LEVEL=${CTEST_PARALLEL_LEVEL:-2}
mkdir -p "$here/build-vtk95"

state() { [ -e "$1" ] && echo cached || echo "not there (built in this run)"; }
dcmtk_state=$(state "$sdk/dcmtk/lib/cmake/dcmtk/DCMTKConfig.cmake")
sdk_state=$(state "$sdk/.sdk-ready")
wheel_state=$(state "$here/build-wheel")
build_state=$(state "$build/build.ninja")
ccache_before=$(ccache --print-stats 2>/dev/null | grep -E '^(direct_cache_hit|preprocessed_cache_hit|cache_miss)\s' | tr '\t' ' ')

: >"$loads"
(while :; do echo "$(date +%s) $(cut -d' ' -f1 /proc/loadavg)" >>"$loads"; sleep 15; done) &
sampler=$!
trap 'kill "$sampler" 2>/dev/null' EXIT
start=$(date +%s)
start_load=$(cut -d' ' -f1-3 /proc/loadavg)
# In a session of its own, so that an interrupted run (TERM, INT: a deadline) stops the whole
# leg and still writes what it reached: the steps done, the tests run so far.
interrupted=0
setsid "$here/scripts/test.sh" --vtk 9.5 "$@" >"$log" 2>&1 &
leg=$!
trap 'interrupted=1; kill -TERM -- -"$leg" 2>/dev/null' TERM INT
wait "$leg"
status=$?
while kill -0 "$leg" 2>/dev/null; do wait "$leg"; status=$?; done
export interrupted
end=$(date +%s)
end_load=$(cut -d' ' -f1-3 /proc/loadavg)
kill "$sampler" 2>/dev/null
ccache_after=$(ccache --print-stats 2>/dev/null | grep -E '^(direct_cache_hit|preprocessed_cache_hit|cache_miss)\s' | tr '\t' ' ')

export start_load end_load dcmtk_state sdk_state wheel_state build_state ccache_before ccache_after
/usr/bin/python3 - "$log" "$loads" "$out" "$start" "$end" "$status" <<'PY'
import re, sys, datetime, os
log, loads, out, start, end, status = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
text = open(log, errors="replace").read()
samples = [tuple(map(float, l.split())) for l in open(loads) if len(l.split()) == 2]
def load(a, b):
    v = [x for t, x in samples if a <= t <= b]
    return "mean %.1f, max %.1f (%d samples)" % (sum(v) / len(v), max(v), len(v)) if v else "no sample"
m = re.search(r"^VTK 9.5 leg: build (\d+) s, tests (\d+) s", text, re.M)
s = re.search(r"^VTK 9.5 leg steps: sdk (\d+) s, wheel (\d+) s, modules (\d+) s", text, re.M)
tests = re.findall(r"^\s*\d+/\d+ Test\s+#\d+: (\S+) \.*\**\s*(Passed|\*\*\*Failed|Failed|\*\*\*Timeout|\*\*\*Skipped|\*\*\*Not Run|Not Run|Exception|\S+.*?)\s+([\d.]+) sec", text, re.M)
summary = re.search(r"^(\d+)% tests passed, (\d+) tests failed out of (\d+)", text, re.M)
skipped = re.findall(r"^\s*\d+ - (\S+) \(Skipped\)", text, re.M)
host = os.uname().nodename
e = os.environ
w = open(out, "w")
w.write("# The VTK 9.5 leg in one go (`scripts/test.sh --vtk 9.5`)\n\n")
w.write("Written by `bench/vtk95-leg.sh` on %s, %d cores, %s, CMAKE_BUILD_PARALLEL_LEVEL=%s, CTEST_PARALLEL_LEVEL=%s. "
        % (host, os.cpu_count(), datetime.datetime.utcfromtimestamp(start).strftime("%Y-%m-%d %H:%M UTC"),
           os.environ["CMAKE_BUILD_PARALLEL_LEVEL"], os.environ["CTEST_PARALLEL_LEVEL"]))
w.write("Load average (1, 5, 15 min) at the start %s, at the end %s. " % (e["start_load"], e["end_load"]))
# Quiet or loaded is judged by the load at the start, before the leg's own work: during the run
# the leg itself keeps both cores busy (its builds and ctest -j2), so the load measured then says
# little about other work beside it. Both are printed. Quiet: fewer runnable jobs than cores.
start_1min = float(e["start_load"].split()[0])
cores = os.cpu_count()
quiet = start_1min < cores
during = ("mean %.1f, max %.1f over %d samples, the leg's own jobs included" %
          (sum(x for _, x in samples) / len(samples), max(x for _, x in samples), len(samples))
          if samples else "no sample")
w.write("**%s**: 1-min load %.2f at the start (%s the %d cores); during the run %s.%s\n\n" % (
        "Quiet machine" if quiet else "Loaded machine", start_1min, "below" if quiet else "at or above", cores,
        during, "" if quiet else " Other work ran before the start: rerun on a quiet machine before quoting these as CI times."))
w.write("Before the run: DCMTK %s; stand-in SDK %s; wheel build tree %s; module build tree %s. "
        "ccache before: %s; after: %s.\n\n" % (e["dcmtk_state"], e["sdk_state"], e["wheel_state"], e["build_state"],
        e["ccache_before"].replace("\n", ", ") or "n/a", e["ccache_after"].replace("\n", ", ") or "n/a"))
w.write("| step | seconds | 1-min load during it |\n|---|---|---|\n")
if s and m:
    t0 = start
    for name, sec in (("SDK (scripts/vtk95-sdk.sh, after install-deps.sh)", int(s.group(1))),
                      ("wheel (scripts/build-wheel.sh)", int(s.group(2))),
                      ("modules (configure + build of build-vtk95/build)", int(s.group(3))),
                      ("tests (ctest)", int(m.group(2)))):
        w.write("| %s | %d | %s |\n" % (name, sec, load(t0, t0 + sec)))
        t0 += sec
else:
    # Stopped early (a failed step, or interrupted): the steps it finished, from the progress lines.
    t0, prev = start, 0
    for name, key in (("SDK (scripts/vtk95-sdk.sh, after install-deps.sh)", "SDK ready"),
                      ("wheel (scripts/build-wheel.sh)", "wheel built"),
                      ("modules (configure + build of build-vtk95/build)", "modules built")):
        p = re.search(r"^VTK 9.5 leg: %s after (\d+) s" % key, text, re.M)
        if not p:
            w.write("| %s | not finished (stopped %d s into it) | %s |\n" % (name, end - t0, load(t0, end)))
            break
        sec = int(p.group(1)) - prev
        w.write("| %s | %d | %s |\n" % (name, sec, load(t0, t0 + sec)))
        t0, prev = t0 + sec, int(p.group(1))
    else:
        w.write("| tests (ctest) | not finished (stopped %d s into it) | %s |\n" % (end - t0, load(t0, end)))
w.write("| **total** (bench/vtk95-leg.sh wall clock) | **%d**%s | %s |\n\n" % (end - start,
        " (interrupted: the leg did not finish)" if e["interrupted"] == "1" else "", load(start, end)))
if summary:
    w.write("ctest: %s%% passed, %s failed out of %s%s. Exit status %d.\n\n" % (summary.group(1), summary.group(2), summary.group(3),
            (", %d skipped: %s" % (len(skipped), ", ".join(skipped))) if skipped else "", status))
else:
    w.write("ctest printed no summary. Exit status %d.\n\n" % status)
if tests:
    bad = [n for n, r, _ in tests if r.strip("* ").strip() != "Passed"]
    w.write("%d tests finished: %d passed, %d not (%s).\n\n" % (len(tests), len(tests) - len(bad), len(bad),
            ", ".join(sorted(bad)) or "none"))
    w.write("| test | result | seconds |\n|---|---|---|\n")
    for name, result, sec in sorted(tests):
        w.write("| %s | %s | %s |\n" % (name, result.strip("* ").strip(), sec))
w.close()
PY
echo "bench/vtk95-leg.sh: wrote $out (exit status $status; log $log)"
exit $status
