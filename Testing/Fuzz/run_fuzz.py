"""Runs a libFuzzer target for a fixed budget as a ctest test (docs/TESTING.md, "Fuzzing").

    run_fuzz.py --fuzzer EXE --seeds DIR --work DIR --runs N [--seed S] [--max-len L]
                [--suppressions FILE] [--require PATH]
    run_fuzz.py --fuzzer EXE --work DIR --inputs FILE... [--format-byte]

The first form fuzzes: a fresh, empty corpus folder (where libFuzzer adds what it finds) plus the
seed folder, -runs=N mutations from a fixed -seed, leak detection on (LSan, with the committed
suppression file), UBSan reports fatal. The same inputs on every run of one build tree: see
deterministic() for what that takes. The second form
runs each input once (regression inputs of earlier findings); --format-byte prefixes each file
with the format byte bench/volume_fuzz.cxx expects, from its extension.

Passes only when the fuzzer exited 0, executed at least the budget, and printed no sanitizer or
libFuzzer finding; a crash's input is kept under WORK/artifacts for reproduction. Exit code 125
(Skipped) when --require names a missing path.
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import time

SKIP = 125
FINDINGS = re.compile(r"ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer)"
                      r"|runtime error:|==\d+== ERROR|SUMMARY: |deadly signal|Test unit written to")
FORMAT_BYTES = {".vti": 0, ".mha": 1, ".nrrd": 2}


def environment(args):
    env = dict(os.environ)
    asan = ["detect_leaks=1", "allocator_may_return_null=0", "handle_abort=1", "symbolize=1",
            "detect_stack_use_after_return=0"]
    env["ASAN_OPTIONS"] = ":".join(asan)
    lsan = ["print_suppressions=1"]
    if args.suppressions:
        lsan.append("suppressions=" + os.path.abspath(args.suppressions))
    env["LSAN_OPTIONS"] = ":".join(lsan)
    env["UBSAN_OPTIONS"] = "print_stacktrace=1:halt_on_error=1"
    symbolizer = "/usr/lib/llvm-14/bin/llvm-symbolizer"  # llvm-14 (scripts/install-deps.sh)
    if "ASAN_SYMBOLIZER_PATH" not in env and os.path.exists(symbolizer):
        env["ASAN_SYMBOLIZER_PATH"] = symbolizer
    # Never a display: the targets render nothing, and the suite runs with DISPLAY unset.
    env.pop("DISPLAY", None)
    return env


def scratch_path(work):
    """The targets' scratch file or folder (bench/fuzz_scratch.h): one fixed-length name per work
    folder, so that neither the process id nor the build tree's path changes the lengths of the
    paths the target allocates."""
    base = "/dev/shm" if os.access("/dev/shm", os.W_OK) else "/tmp"
    digest = hashlib.sha1(os.path.abspath(work).encode()).hexdigest()[:12]
    return os.path.join(base, "medvis-fuzz-" + digest)


def remove_scratch(path):
    shutil.rmtree(path, ignore_errors=True)
    for stale in (path, path + ".dcm"):
        if os.path.isfile(stale):
            os.remove(stale)


def deterministic(command):
    """A campaign from a fixed -seed is only repeatable when nothing else steers libFuzzer:
    instrumented code branches on heap addresses (address-space randomisation moves them), and
    comparisons of heap addresses enter libFuzzer's CMP dictionary. So: no randomisation
    (setarch -R), no CMP tracing (-use_cmp=0: the seeds are valid files, the magic words are in
    them already), no re-reading of the corpus folder on a timer (-reload=0).
    bench/fuzz_repeat.sh measures both ways (bench/results/fuzz-repeat.md). bench/fuzz.sh keeps
    CMP tracing for long campaigns. Returns the command and a note for the log."""
    flags = ["-use_cmp=0", "-reload=0"]
    setarch = shutil.which("setarch")
    if setarch and subprocess.run([setarch, "-R", "true"], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL).returncode == 0:
        return [setarch, "-R"] + command + flags, "address-space randomisation off (setarch -R)"
    # Still a valid campaign, but not the same inputs every run: say so in the log.
    return command + flags, ("WARNING: setarch -R is not available here: this campaign may not "
                             "repeat exactly (different heap addresses steer libFuzzer)")


def run(command, env, log_path):
    start = time.monotonic()
    with open(log_path, "w") as log:
        result = subprocess.run(command, env=env, stdout=log, stderr=subprocess.STDOUT)
    elapsed = time.monotonic() - start
    with open(log_path, errors="replace") as log:
        text = log.read()
    return result.returncode, text, elapsed


def report_findings(text, log_path):
    lines = text.splitlines()
    hits = [i for i, line in enumerate(lines) if FINDINGS.search(line)]
    for i in hits[:3]:
        print("\n".join(lines[max(0, i - 2):i + 30]))
        print("...")
    print("full log:", log_path)
    return len(hits)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fuzzer", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--seeds")
    p.add_argument("--runs", type=int, default=0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--max-len", type=int, default=0)
    p.add_argument("--suppressions")
    p.add_argument("--require", action="append", default=[])
    p.add_argument("--inputs", nargs="*")
    p.add_argument("--format-byte", action="store_true")
    args = p.parse_args()

    for path in args.require:
        if not os.path.exists(path):
            print("SKIPPED: %s is missing" % path)
            return SKIP
    if not os.path.isfile(args.fuzzer):
        print("FAILED: no fuzzer at %s (the MedVis.Fuzz.Build fixture builds it)" % args.fuzzer)
        return 1
    shutil.rmtree(args.work, ignore_errors=True)
    artifacts = os.path.join(args.work, "artifacts")
    os.makedirs(artifacts)
    env = environment(args)
    scratch = scratch_path(args.work)
    remove_scratch(scratch)  # a crashed run leaves its files
    env["MEDVIS_FUZZ_SCRATCH"] = scratch
    log_path = os.path.join(args.work, "fuzz.log")
    common = ["-rss_limit_mb=2048", "-timeout=30", "-artifact_prefix=" + artifacts + "/"]

    if args.inputs is not None:
        inputs = []
        for path in args.inputs:
            if args.format_byte:
                ext = os.path.splitext(path)[1].lower()
                if ext not in FORMAT_BYTES:
                    print("FAILED: %s: no format byte for %s" % (path, ext))
                    return 1
                staged = os.path.join(args.work, os.path.basename(path))
                with open(path, "rb") as f, open(staged, "wb") as g:
                    g.write(bytes([FORMAT_BYTES[ext]]) + f.read())
                path = staged
            inputs.append(path)
        if not inputs:
            print("FAILED: no regression inputs given")
            return 1
        rc, text, elapsed = run([args.fuzzer] + common + inputs, env, log_path)
        executed = len(re.findall(r"^Executed .* in \d+ ms", text, re.M))
        findings = report_findings(text, log_path) if FINDINGS.search(text) or rc else 0
        if rc != 0 or findings or executed != len(inputs):
            print("FAILED: exit code %d, %d of %d inputs executed, %d findings"
                  % (rc, executed, len(inputs), findings))
            return 1
        print("regression inputs: %d executed, 0 crashes, 0 leaks (%.1f s)" % (executed, elapsed))
        return 0

    if not args.seeds or not os.path.isdir(args.seeds) or not os.listdir(args.seeds):
        print("FAILED: no seed corpus in %s (the corpus fixture writes it)" % args.seeds)
        return 1
    if args.runs <= 0:
        print("FAILED: --runs must be positive")
        return 1
    corpus = os.path.join(args.work, "corpus")
    os.makedirs(corpus)
    seeds = len(os.listdir(args.seeds))
    command = [args.fuzzer] + common + ["-runs=%d" % args.runs, "-seed=%d" % args.seed,
                                        "-print_final_stats=1"]
    if args.max_len:
        command.append("-max_len=%d" % args.max_len)
    command += [corpus, args.seeds]
    command, note = deterministic(command)
    print(" ".join(command))
    print(note)
    rc, text, elapsed = run(command, env, log_path)
    stats = dict(re.findall(r"^stat::(\w+):\s+(\d+)", text, re.M))
    executed = int(stats.get("number_of_executed_units", 0))
    coverage = re.findall(r"^#\d+\s+(?:DONE|INITED)\s+cov: (\d+) ft: (\d+)", text, re.M)
    findings = report_findings(text, log_path) if FINDINGS.search(text) or rc else 0
    found = sorted(os.listdir(artifacts))
    if rc != 0 or findings or found or executed < args.runs:
        print("FAILED: exit code %d, %d of %d runs executed, %d findings, artifacts: %s"
              % (rc, executed, args.runs, findings, ", ".join(found) or "none"))
        return 1
    new = len(os.listdir(corpus))
    print("fuzzed %d runs in %.1f s (%.0f exec/s) from %d seeds: 0 crashes, 0 leaks, "
          "0 sanitizer reports; %d new corpus inputs; coverage %s; peak RSS %s MB"
          % (executed, elapsed, executed / max(elapsed, 1e-3), seeds, new,
             "cov %s ft %s" % coverage[-1] if coverage else "n/a", stats.get("peak_rss_mb", "?")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
