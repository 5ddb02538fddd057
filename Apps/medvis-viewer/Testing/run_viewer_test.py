"""Runs medvis-viewer's self-test and compares its screenshots with their baselines.

    run_viewer_test.py --viewer EXE --out DIR --baselines DIR --prefix NAME --compare compare_png.py
                       --shots a b c [--data PATH --skip-missing]
    run_viewer_test.py --viewer EXE --out DIR --expect-bad-input
    run_viewer_test.py --viewer EXE --out DIR --geometry-test [--raw-geometry] --data FOLDER
                       [--match REGEX ...] [--roundness SHOT LO HI ...]
    run_viewer_test.py --compare-only --expect-missing ...     (proof that a missing file fails)

A screenshot OUT/<shot>.png is compared with BASELINES/<prefix><Shot>.png; a missing screenshot or
baseline is a failure. Exit code 125 (skip) is passed through from the viewer.

--geometry-test runs the viewer's geometry self-test (MedVisSelfTest::runGeometry) on a DICOM
folder; --match checks its output, --roundness measures the ball's silhouette in OUT/<SHOT>.png
(Testing/silhouette_roundness.py: principal axes ratio in [LO, HI]; a missing file fails).
"""
import argparse
import os
import re
import subprocess
import sys
import time

SKIP = 125
TESTING = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "Testing")


def compare(args, shot):
    test = os.path.join(args.out, f"{shot}.png")
    baseline = os.path.join(args.baselines, f"{args.prefix}{shot[:1].upper()}{shot[1:]}.png")
    result = subprocess.run([sys.executable, args.compare, test, baseline],
                            capture_output=True, text=True)
    sys.stdout.write(result.stdout)
    sys.stdout.write(result.stderr)
    return result.returncode == 0, result.stdout + result.stderr


def run_viewer(args, extra):
    command = [args.viewer, "--self-test", args.out] + extra
    print("running:", " ".join(command), flush=True)
    start = time.time()
    result = subprocess.run(command, capture_output=True, text=True, timeout=args.timeout)
    sys.stdout.write(result.stdout)
    sys.stdout.write(result.stderr)
    print(f"viewer exit code {result.returncode} after {time.time() - start:.1f} s", flush=True)
    return result


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--viewer")
    parser.add_argument("--out", required=True)
    parser.add_argument("--baselines")
    parser.add_argument("--prefix", default="Viewer")
    parser.add_argument("--compare")
    parser.add_argument("--shots", nargs="*", default=[])
    parser.add_argument("--data")
    parser.add_argument("--skip-missing", action="store_true")
    parser.add_argument("--view-size")
    parser.add_argument("--compare-only", action="store_true")
    parser.add_argument("--expect-missing", action="store_true")
    parser.add_argument("--expect-bad-input", action="store_true")
    parser.add_argument("--timeout", type=float, default=220)
    parser.add_argument("--geometry-test", action="store_true")
    parser.add_argument("--raw-geometry", action="store_true")
    parser.add_argument("--labels-test", action="store_true")
    parser.add_argument("--overlay-test", action="store_true")
    parser.add_argument("--match", action="append", default=[])
    parser.add_argument("--roundness", nargs=3, action="append", default=[],
                        metavar=("SHOT", "LO", "HI"))
    args = parser.parse_args()

    if args.geometry_test:
        for shot, _, _ in args.roundness:
            path = os.path.join(args.out, f"{shot}.png")
            if os.path.exists(path):
                os.remove(path)
        extra = ["--geometry-test"] + (["--raw-geometry"] if args.raw_geometry else [])
        if args.view_size:
            extra += ["--view-size", args.view_size]
        result = run_viewer(args, extra + [args.data])
        output = result.stdout + result.stderr
        failures = []
        if result.returncode != 0:
            failures.append(f"the geometry self-test exited with {result.returncode}")
        for pattern in args.match:
            if not re.search(pattern, output, re.MULTILINE):
                failures.append(f"output does not match /{pattern}/")
        sys.path.insert(0, TESTING)
        import silhouette_roundness
        for shot, lo, hi in args.roundness:
            why = silhouette_roundness.check(os.path.join(args.out, f"{shot}.png"), float(lo),
                                             float(hi), label=shot)
            if why:
                failures.append(why)
        if failures:
            sys.exit("FAILED: " + "; ".join(failures))
        print(f"viewer geometry test passed: {len(args.roundness)} screenshots measured")
        return

    if args.expect_bad_input:
        os.makedirs(args.out, exist_ok=True)
        empty = os.path.join(args.out, "empty-folder")
        os.makedirs(empty, exist_ok=True)
        junk = os.path.join(args.out, "junk.nrrd")
        with open(junk, "w") as f:
            f.write("NRRD0004\nnot really\n")
        short = os.path.join(args.out, "truncated.nrrd")
        with open(short, "wb") as f:
            f.write(b"NRRD0004\ntype: short\ndimension: 3\nsizes: 64 64 64\n"
                    b"encoding: raw\nendian: little\n\n" + bytes(1000))
        text_file = os.path.join(args.out, "notes.txt")
        with open(text_file, "w") as f:
            f.write("not a volume\n")
        cases = [os.path.join(args.out, "does-not-exist"), empty, junk, short, text_file]
        for case in cases:
            result = run_viewer(args, [case])
            text = result.stdout + result.stderr
            if result.returncode != 2 or "ERROR: cannot load" not in text:
                sys.exit(f"FAILED: {case}: expected exit code 2 and an error message, "
                         f"got {result.returncode}")
        print("bad input refused: every case gave a message and exit code 2")
        return

    if not args.compare_only:
        extra = []
        if args.skip_missing:
            extra.append("--skip-missing")
        if args.view_size:
            extra += ["--view-size", args.view_size]
        if args.labels_test:
            extra.append("--labels-test")
        if args.overlay_test:
            extra.append("--overlay-test")
        if args.data:
            extra.append(args.data)
        result = run_viewer(args, extra)
        if result.returncode == SKIP:
            sys.exit(SKIP)
        if result.returncode != 0:
            sys.exit(f"FAILED: the self-test exited with {result.returncode}")

    failures = []
    for shot in args.shots:
        ok, text = compare(args, shot)
        if not ok:
            failures.append((shot, text))
    if args.expect_missing:
        if len(failures) == len(args.shots) and all("does not exist" in t for _, t in failures):
            print("failed as expected: every comparison with a missing file failed")
            return
        sys.exit("FAILED: a comparison with a missing file did not fail")
    if failures:
        sys.exit("FAILED: screenshots differ or are missing: " + ", ".join(s for s, _ in failures))
    print(f"viewer test passed: self-test and {len(args.shots)} screenshots match their baselines")


if __name__ == "__main__":
    main()
