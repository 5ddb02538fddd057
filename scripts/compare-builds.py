#!/usr/bin/python3
"""Renders every image the test suite makes with two build trees and compares them pixel by pixel.

    scripts/compare-builds.py OLD_BUILD NEW_BUILD [--out DIR] [--report FILE] [-j N]
                              [-E REGEX] [--ignore REGEX] [--max-diff 1] [--min-zero 0.999]
                              [--reuse | --reuse-old]

Used to show that a change which must not change what users see (a refactor) kept every image: the
suite runs in each tree with MEDVIS_CAPTURE_DIR set, so every C++ test capture and baseline
comparison writes its image (Testing/Cxx/MedVisTestHelpers.h); the PNGs the
applications and examples write under Testing/Temporary are collected too. Each image of one tree
is compared with the same-named image of the other: a pixel's difference is its largest channel
difference in 8-bit steps. The run fails (exit 1) when an image exists on one side only, when any
pixel differs by more than --max-diff, or when fewer than --min-zero of all pixels are identical;
the report lists every image that differs at all. Whether tests pass against their baselines is
ctest's business; both trees' ctest exit codes are reported.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

import struct
import zlib

# Tests that render no comparable image or only add time (fuzzers, soaks, mutation, installs).
DEFAULT_EXCLUDE = "Fuzz|Soak|Mutat|Install|Downstream|Sanitiz"
# Images that differ between two runs of the SAME build: the viewer's whole-window screenshots
# show the measured frame time in the status bar. Listed in the report, never compared.
DEFAULT_IGNORE = r"viewer-window\.png$"


def run_suite(build, dest, jobs, exclude):
    if os.path.isdir(dest):
        shutil.rmtree(dest)
    os.makedirs(dest)
    env = dict(os.environ, MEDVIS_CAPTURE_DIR=dest)
    for var in ("DISPLAY", "XAUTHORITY", "WAYLAND_DISPLAY"):
        env.pop(var, None)
    temporary = os.path.join(build, "Testing", "Temporary")
    # Old PNGs from earlier runs must not be mistaken for this run's.
    for root, _, files in os.walk(temporary):
        for name in files:
            if name.endswith(".png"):
                os.remove(os.path.join(root, name))
    started = time.time()
    rc = subprocess.call(["ctest", "--test-dir", build, "-j", str(jobs), "-E", exclude,
                          "--output-on-failure"], env=env,
                         stdout=open(os.path.join(dest, "ctest.log"), "w"), stderr=subprocess.STDOUT)
    for root, _, files in os.walk(temporary):
        for name in files:
            if name.endswith(".png"):
                rel = os.path.relpath(os.path.join(root, name), temporary)
                target = os.path.join(dest, "tmp", rel)
                os.makedirs(os.path.dirname(target), exist_ok=True)
                shutil.copyfile(os.path.join(root, name), target)
    return rc, time.time() - started


def images(dest):
    found = {}
    for root, _, files in os.walk(dest):
        for name in files:
            if name.endswith(".ppm") or name.endswith(".png"):
                path = os.path.join(root, name)
                found[os.path.relpath(path, dest)] = path
    return found


def decode_png(data):
    """(width, height, channels, bytes) of an 8-bit, non-interlaced PNG; ValueError otherwise.

    Plain Python (no VTK, no numpy): only images whose files differ are decoded."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, header = 8, [], None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if len(body) != length:
            raise ValueError("truncated chunk")
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    if not header or not idat:
        raise ValueError("no image header or data")
    width, height, depth, colour, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or interlace or channels is None:
        raise ValueError(f"unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    out = bytearray(stride * height)
    previous = bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + ((left + up) >> 1)) & 255
            elif kind == 4:
                corner = previous[i - channels] if i >= channels else 0
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        out[y * stride:(y + 1) * stride] = line
        previous = line
    return width, height, channels, bytes(out)


def load(path):
    """(width, height, channels, bytes) of a PPM (P6) or PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if path.endswith(".ppm"):
        parts = data.split(b"\n", 3)
        width, height = (int(v) for v in parts[1].split())
        return width, height, 3, parts[3]
    return decode_png(data)


def compare(a_path, b_path):
    """(pixels, identical, histogram {diff: count}, bounding box of differing pixels) or an error."""
    with open(a_path, "rb") as fa, open(b_path, "rb") as fb:
        if fa.read() == fb.read():  # the same file: the same image (also for a test's non-images)
            return "same", None
    try:
        wa, ha, ca, da = load(a_path)
        wb, hb, cb, db = load(b_path)
    except (ValueError, zlib.error) as error:
        return None, f"files differ and cannot be compared as images ({error})"
    if (wa, ha, ca) != (wb, hb, cb):
        return None, f"size {wa}x{ha}x{ca} against {wb}x{hb}x{cb}"
    pixels = wa * ha
    if da == db:
        return (pixels, pixels, {}, None), None
    histogram = {}
    box = [wa, ha, -1, -1]
    for p in range(pixels):
        base = p * ca
        worst = max(abs(da[base + c] - db[base + c]) for c in range(ca))
        if worst:
            histogram[worst] = histogram.get(worst, 0) + 1
            x, y = p % wa, p // wa
            box = [min(box[0], x), min(box[1], y), max(box[2], x), max(box[3], y)]
    identical = pixels - sum(histogram.values())
    return (pixels, identical, histogram, box), None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--out", default="/tmp/medvis-compare-builds")
    parser.add_argument("--report", default=None, help="markdown report to write")
    parser.add_argument("-j", type=int, default=os.cpu_count() or 2)
    parser.add_argument("-E", default=DEFAULT_EXCLUDE, help="ctest exclusion regex")
    parser.add_argument("--ignore", default=DEFAULT_IGNORE,
                        help="regex of image names not compared (they vary from run to run)")
    parser.add_argument("--max-diff", type=int, default=1)
    parser.add_argument("--min-zero", type=float, default=0.999)
    parser.add_argument("--reuse", action="store_true", help="compare the captures of an earlier run")
    parser.add_argument("--reuse-old", action="store_true",
                        help="take the old tree's captures from an earlier run in --out, run only the new")
    args = parser.parse_args()

    sides = {}
    for label, build in (("old", args.old), ("new", args.new)):
        dest = os.path.join(args.out, label)
        if args.reuse or (args.reuse_old and label == "old"):
            sides[label] = (None, None, images(dest))
            continue
        rc, seconds = run_suite(os.path.abspath(build), dest, args.j, args.E)
        sides[label] = (rc, seconds, images(dest))
        print(f"{label}: {build}: ctest exit {rc} in {seconds:.0f} s, {len(sides[label][2])} images")

    old, new = sides["old"][2], sides["new"][2]
    problems = []
    rows = []
    total = identical_total = 0
    worst_total = 0
    ignored = []
    for name in sorted(set(old) | set(new)):
        if args.ignore and re.search(args.ignore, name):
            ignored.append(name)
            continue
        if name not in old or name not in new:
            problems.append(f"`{name}` exists only in the {'new' if name in new else 'old'} tree")
            continue
        result, error = compare(old[name], new[name])
        if error:
            problems.append(f"`{name}`: {error}")
            continue
        if result == "same":
            try:
                width, height, _, _ = load(old[name])
            except (ValueError, zlib.error):  # a test's deliberately broken input: not an image
                continue
            result = (width * height, width * height, {}, None)
        pixels, identical, histogram, box = result
        total += pixels
        identical_total += identical
        worst = max(histogram) if histogram else 0
        worst_total = max(worst_total, worst)
        if histogram:
            items = sorted(histogram.items())
            spread = ", ".join(f"{count} px at {diff}/255" for diff, count in items[:4])
            if len(items) > 4:
                spread += f", ... up to {items[-1][0]}/255"
            rows.append(f"| `{name}` | {pixels} | {pixels - identical} | {spread} | "
                        f"x {box[0]}-{box[2]}, y {box[1]}-{box[3]} |")
        if worst > args.max_diff:
            problems.append(f"`{name}`: a pixel differs by {worst}/255 (bound {args.max_diff})")
    zero_fraction = identical_total / total if total else 0.0
    if not total:
        problems.append("no image was compared")
    if zero_fraction < args.min_zero:
        problems.append(f"{zero_fraction:.6f} of pixels identical (bound {args.min_zero})")

    lines = ["# Old against new build: every test image", "",
             f"Made by `scripts/compare-builds.py {args.old} {args.new}`.", "",
             f"- images compared: {len((set(old) & set(new)) - set(ignored))} "
             f"(old tree {len(old)}, new tree {len(new)})",
             f"- pixels compared: {total}, identical: {identical_total} ({100 * zero_fraction:.4f}%)",
             f"- largest difference: {worst_total}/255 (bound {args.max_diff}/255, "
             f"at least {100 * args.min_zero:.1f}% identical)"]
    if ignored:
        lines.append(f"- not compared (they vary between two runs of one build): "
                     + ", ".join(f"`{n}`" for n in ignored))
    for label in ("old", "new"):
        rc, seconds, _ = sides[label]
        if rc is not None:
            lines.append(f"- {label} tree ctest exit code {rc} ({seconds:.0f} s)")
    lines.append("")
    if rows:
        lines += ["| image | pixels | differing | differences | where |", "|---|---|---|---|---|"] + rows
    else:
        lines.append("Every compared image is identical, pixel for pixel.")
    lines.append("")
    lines.append("Verdict: " + ("PASS" if not problems else "FAIL"))
    lines += [f"- {p}" for p in problems]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.report:
        with open(args.report, "w") as f:
            f.write(text)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
