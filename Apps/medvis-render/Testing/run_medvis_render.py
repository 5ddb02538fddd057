"""Runs medvis-render for a ctest entry and checks what ctest alone cannot check exactly.

    run_medvis_render.py [--rc N] [--match REGEX ...] [--requires PATH] [--compare OUT BASELINE]
                         [--no-match REGEX ...] [--absent FILE ...] [--clean-dir DIR]
                         [--roundness PNG LO HI ...]
                         -- medvis-render ARGS...

--rc N        the exact exit code expected (default 0): a crash (negative code, signal) or any
              other failure cannot pass, unlike WILL_FAIL.
--match R     a regular expression that stdout+stderr must match (repeatable).
--no-match R  a regular expression that stdout+stderr must NOT match (repeatable).
--requires P  exit 125 (ctest SKIP_RETURN_CODE) with a message when P does not exist.
--compare O B after the run, compare the PNG O with the baseline B (Testing/compare_png.py).
--expect-different  the comparison must FAIL (proof that a wrong baseline is caught).
--absent F    F must not exist after the run (repeatable).
--clean-dir D D must hold no temporary file of medvis-render after the run.
--roundness P LO HI  after the run, the silhouette in the PNG P must have a principal-axes
              ratio in [LO, HI] (Testing/silhouette_roundness.py: 1 = round); repeatable.
"""
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TESTING = os.path.join(HERE, "..", "..", "..", "Testing")
COMPARE = os.path.join(TESTING, "compare_png.py")


def main():
    argv = sys.argv[1:]
    if "--" not in argv:
        sys.exit("ERROR: usage: run_medvis_render.py [checks] -- command ...")
    split = argv.index("--")
    parser = argparse.ArgumentParser()
    parser.add_argument("--rc", type=int, default=0)
    parser.add_argument("--match", action="append", default=[])
    parser.add_argument("--no-match", action="append", default=[])
    parser.add_argument("--requires")
    parser.add_argument("--compare", nargs=2)
    parser.add_argument("--expect-different", action="store_true")
    parser.add_argument("--absent", action="append", default=[])
    parser.add_argument("--clean-dir")
    parser.add_argument("--roundness", nargs=3, action="append", default=[],
                        metavar=("PNG", "LO", "HI"))
    args = parser.parse_args(argv[:split])
    command = argv[split + 1:]

    if args.requires and not os.path.exists(args.requires):
        print(f"SKIPPED: {args.requires} is missing (MEDVIS_DATA_DIR): reported as skipped, "
              "not passed")
        sys.exit(125)
    roundness = [(png, float(lo), float(hi)) for png, lo, hi in args.roundness]
    for path in args.absent + ([args.compare[0]] if args.compare else []) + \
            [png for png, _, _ in roundness]:
        if os.path.exists(path):
            os.remove(path)

    print("running:", " ".join(command), flush=True)
    proc = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=300)
    output = proc.stdout
    sys.stdout.write(output)
    failures = []
    if proc.returncode != args.rc:
        failures.append(f"exit code {proc.returncode}, expected {args.rc}")
    for pattern in args.match:
        if not re.search(pattern, output, re.MULTILINE):
            failures.append(f"output does not match /{pattern}/")
    for pattern in args.no_match:
        found = re.search(pattern, output, re.MULTILINE)
        if found:
            failures.append(f"output matches /{pattern}/ (\"{found.group(0)}\"), it must not")
    for path in args.absent:
        if os.path.exists(path):
            failures.append(f"{path} exists")
    if args.clean_dir:
        left = [f for f in os.listdir(args.clean_dir) if f.startswith(".medvis-render-")]
        if left:
            failures.append(f"temporary files left in {args.clean_dir}: {left}")
    if args.compare and not failures:
        result = subprocess.run([sys.executable, COMPARE, args.compare[0], args.compare[1]])
        if args.expect_different:
            if result.returncode == 0:
                failures.append("the comparison accepted a wrong baseline")
            elif not os.path.isfile(args.compare[0]):
                failures.append("no image was written")
        elif result.returncode != 0:
            failures.append("the image differs from its baseline (or is missing)")
    if roundness and not failures:
        sys.path.insert(0, TESTING)
        import silhouette_roundness
        for png, lo, hi in roundness:
            why = silhouette_roundness.check(png, lo, hi)
            if why:
                failures.append(why)
    if failures:
        for f in failures:
            print("CHECK FAILED:", f)
        sys.exit(1)
    print("medvis-render test passed")


if __name__ == "__main__":
    main()
