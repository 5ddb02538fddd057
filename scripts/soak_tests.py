"""The suite N times in a row, with failures and timings per test (run by scripts/soak-tests.sh).

Each run is `ctest --output-on-failure -j<cores>` with DISPLAY unset, as scripts/test.sh runs it,
with a JUnit file per run (ctest --output-junit) from which every test's status and time are read.
A run counts as clean when ctest exits 0 and no test failed or timed out. The report says, per test,
how often it failed and its slowest time against its ctest TIMEOUT (a test close to its timeout on
a loaded machine is the next flake).
"""
import argparse
import csv
import datetime
import json
import multiprocessing
import os
import platform
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
FIELDS = ["run", "started", "busy", "wall_s", "tests", "failed", "not_run", "skipped", "failed_tests",
          "commit"]


def busy_loop():
    while True:
        pass


def test_timeouts(build):
    """{test name: TIMEOUT seconds} from ctest's own description of the suite."""
    out = subprocess.run(["ctest", "--show-only=json-v1"], cwd=build, capture_output=True,
                         text=True, check=True).stdout
    timeouts = {}
    for test in json.loads(out)["tests"]:
        value = 1500.0  # ctest's default
        for prop in test.get("properties", []):
            if prop["name"] == "TIMEOUT":
                value = float(prop["value"])
        timeouts[test["name"]] = value
    return timeouts


def read_junit(path):
    """[(name, status, seconds)]: status is passed, failed, skipped or notrun."""
    results = []
    for case in ET.parse(path).getroot().iter("testcase"):
        status = case.get("status", "")
        skipped = case.find("skipped")
        if status == "notrun" and skipped is not None:
            # ctest writes every NOT_RUN test this way: a SKIP_RETURN_CODE test ("Skipped") is
            # not a failure; a test not run for a failed fixture or a missing file is.
            message = skipped.get("message", "")
            status = "skipped" if message.startswith(("Skipped", "SKIP_")) else "notrun"
        if case.find("failure") is not None or case.find("error") is not None:
            status = "failed" if status in ("", "run", "fail") else status
        if status == "run":
            status = "passed"
        results.append((case.get("name"), status or "passed", float(case.get("time", 0))))
    return results


def commit_of(root):
    try:
        return subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def run_suite(build, jobs, extra, junit, busy):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "XAUTHORITY", "WAYLAND_DISPLAY")}
    hog = None
    if busy:
        hog = multiprocessing.Process(target=busy_loop, daemon=True)
        hog.start()
    try:
        start = time.monotonic()
        result = subprocess.run(["ctest", "--output-on-failure", "-j", str(jobs),
                                 "--output-junit", junit] + extra,
                                cwd=build, env=env, capture_output=True, text=True)
        wall = time.monotonic() - start
    finally:
        if hog:
            hog.terminate()
            hog.join()
    return result, wall


def write_report(out_dir, rows, per_test, timeouts, machine):
    clean = [r for r in rows if int(r["failed"]) == 0 and int(r["not_run"]) == 0]
    lines = ["# Flakes: the whole suite, again and again", "",
             f"Written by `scripts/soak-tests.sh` ({machine}). Each run is the README's test",
             "command's ctest (DISPLAY unset, `ctest -j<cores>`) on an up-to-date build; *busy* runs had",
             "one CPU-bound process beside the suite. Nothing here is typed by hand.", "",
             f"**{len(rows)} runs, {len(clean)} clean, "
             f"{sum(int(r['failed']) + int(r['not_run']) for r in rows)} test failures in all.**", "",
             "*skipped* are tests that exit with the skip code because an optional input is missing (the",
             "real DICOM series under MEDVIS_DATA_DIR); they neither pass nor fail.", "",
             "| run | started (UTC) | commit | busy | wall time | tests | failed | not run | skipped | failed tests |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['run']} | {r['started']} | {r['commit']} | {'yes' if str(r['busy']) == '1' else 'no'} | "
                     f"{float(r['wall_s']):.0f} s | {r['tests']} | {r['failed']} | {r['not_run']} | {r.get('skipped', '?')} | "
                     f"{r['failed_tests'] or '-'} |")
    failing = {name: v for name, v in per_test.items() if v["failed"]}
    lines += ["", "## Failures per test", ""]
    if failing:
        lines += ["| test | failed | runs |", "|---|---|---|"]
        for name, v in sorted(failing.items(), key=lambda kv: -kv[1]["failed"]):
            lines.append(f"| {name} | {v['failed']} | {v['runs']} |")
    else:
        lines.append("None: no test failed in any run.")
    lines += ["", "## Closest to their timeout", "",
              "Each test's slowest time over the runs above against its ctest TIMEOUT (a flake waiting",
              "to happen is a test near 100% on a loaded machine).", "",
              "| test | slowest | median | timeout | slowest / timeout |", "|---|---|---|---|---|"]
    ranked = sorted(per_test.items(), key=lambda kv: -max(kv[1]["times"] or [0]) / timeouts.get(kv[0], 1500))
    for name, v in ranked[:15]:
        times = sorted(v["times"]) or [0]
        slowest, median = times[-1], times[len(times) // 2]
        limit = timeouts.get(name, 1500.0)
        lines.append(f"| {name} | {slowest:.1f} s | {median:.1f} s | {limit:.0f} s | {100 * slowest / limit:.0f}% |")
    with open(os.path.join(out_dir, "flakes.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", type=int)
    parser.add_argument("--build", required=True)
    parser.add_argument("--busy", type=int, default=0, help="the last K runs with a CPU hog beside")
    parser.add_argument("--append", action="store_true")
    parser.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    args = parser.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    args.ctest_args = extra
    args.build = os.path.abspath(args.build)
    if args.runs < 1 or not 0 <= args.busy <= args.runs:
        sys.exit("error: N >= 1 runs and 0 <= --busy K <= N")
    if not os.path.isfile(os.path.join(args.build, "CTestTestfile.cmake")):
        sys.exit(f"error: {args.build} is not a configured build (scripts/build.sh)")
    os.makedirs(args.out, exist_ok=True)
    csv_path, junit_dir = os.path.join(args.out, "flakes.csv"), os.path.join(args.build, "soak-junit")
    os.makedirs(junit_dir, exist_ok=True)

    rows = []
    if args.append and os.path.isfile(csv_path):
        with open(csv_path) as f:
            rows = list(csv.DictReader(f))
    timeouts = test_timeouts(args.build)
    per_test = {}
    # Per-test times of earlier runs come from their JUnit files where they are still there.
    for r in rows:
        path = os.path.join(junit_dir, f"run-{r['run']}.xml")
        if os.path.isfile(path):
            for name, status, seconds in read_junit(path):
                entry = per_test.setdefault(name, {"failed": 0, "runs": 0, "times": []})
                entry["runs"] += 1
                entry["failed"] += status in ("failed", "notrun")
                entry["times"].append(seconds)
    machine = (f"{platform.node()}, {os.cpu_count()} cores, "
               f"{os.sysconf('SC_PAGE_SIZE') * os.sysconf('SC_PHYS_PAGES') / 2**30:.0f} GiB")
    commit = commit_of(ROOT)
    first = int(rows[-1]["run"]) + 1 if rows else 1
    for i in range(args.runs):
        number, busy = first + i, i >= args.runs - args.busy
        junit = os.path.join(junit_dir, f"run-{number}.xml")
        if os.path.exists(junit):
            os.remove(junit)
        started = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M")
        result, wall = run_suite(args.build, args.jobs, args.ctest_args, junit, busy)
        cases = read_junit(junit) if os.path.isfile(junit) else []
        failed = [n for n, s, _ in cases if s == "failed"]
        not_run = [n for n, s, _ in cases if s == "notrun"]
        skipped = [n for n, s, _ in cases if s == "skipped"]
        if result.returncode != 0 and not failed and not not_run:
            failed = ["(ctest exit %d)" % result.returncode]
        for name, status, seconds in cases:
            entry = per_test.setdefault(name, {"failed": 0, "runs": 0, "times": []})
            entry["runs"] += 1
            entry["failed"] += status in ("failed", "notrun")
            entry["times"].append(seconds)
        if failed or not_run:
            # Keep what the failing tests printed: a failure without a reason is a bug to find.
            with open(os.path.join(junit_dir, f"run-{number}.log"), "w") as f:
                f.write(result.stdout + result.stderr)
        rows.append({"run": number, "started": started, "busy": int(busy), "wall_s": f"{wall:.1f}",
                     "tests": len(cases), "failed": len(failed), "not_run": len(not_run), "skipped": len(skipped),
                     "failed_tests": " ".join(failed + not_run), "commit": commit})
        print(f"run {number}: {wall:.0f} s, {len(cases)} tests, {len(failed)} failed, "
              f"{len(not_run)} not run{' (busy)' if busy else ''} {' '.join(failed + not_run)}",
              flush=True)
        with open(csv_path, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=FIELDS)
            writer.writeheader()
            writer.writerows(rows)
        write_report(args.out, rows, per_test, timeouts, machine)
    bad = sum(1 for r in rows[-args.runs:] if int(r["failed"]) or int(r["not_run"]))
    print(f"{args.runs} runs, {bad} with failures; report: {os.path.join(args.out, 'flakes.md')}")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
