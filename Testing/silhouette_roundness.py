"""Measures how round the silhouette of a rendered object is, from a PNG.

    silhouette_roundness.py IMAGE.png [--min R] [--max R] [--threshold T]

The silhouette is the largest 4-connected set of pixels that differ from the background (the
colour of the image's four corners, which must agree) by more than T in some channel (default 40
of 255); smaller sets (a text overlay) are left out. Its roundness is the ratio of its principal
axes from the second moments, sqrt(l1 / l2) with l1 >= l2 the eigenvalues of the pixel
coordinates' covariance: 1 for a disc, a / b for an ellipse of semi-axes a, b, at any rotation
(a sheared disc is an ellipse). A disc and a square both have the ratio 1, so the silhouette
must also be an ellipse: its "ellipse fill", the area divided by that of the ellipse with the
same second moments (4 pi sqrt(l1 l2)), must lie within 2% of 1 (a square gives 0.955). The
ratio of the bounding box's sides is printed too.

Exit code 1 when the roundness lies outside [--min, --max], when the silhouette is not an
ellipse, when the corners disagree, when there is no silhouette, or when it touches the image
border (cut off: not measurable).
"""
import argparse
import collections
import math
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def load_rgb(path):
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path} does not exist")
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    pixels = vtk_to_numpy(scalars).reshape(height, width, scalars.GetNumberOfComponents())
    return pixels[:, :, :3].astype(numpy.int32)


def largest_component(mask):
    """The largest 4-connected component of a boolean image, as a boolean image."""
    height, width = mask.shape
    seen = numpy.zeros_like(mask)
    best = None
    best_size = 0
    for start_y, start_x in zip(*numpy.nonzero(mask)):
        if seen[start_y, start_x]:
            continue
        seen[start_y, start_x] = True
        queue = collections.deque([(start_y, start_x)])
        members = []
        while queue:
            y, x = queue.popleft()
            members.append((y, x))
            for ny, nx in ((y - 1, x), (y + 1, x), (y, x - 1), (y, x + 1)):
                if 0 <= ny < height and 0 <= nx < width and mask[ny, nx] and not seen[ny, nx]:
                    seen[ny, nx] = True
                    queue.append((ny, nx))
        if len(members) > best_size:
            best_size = len(members)
            best = members
    result = numpy.zeros_like(mask)
    if best:
        ys, xs = zip(*best)
        result[list(ys), list(xs)] = True
    return result


def measure(path, threshold=40):
    """Returns a dict: roundness (principal axes ratio), ellipse_fill, box_ratio, area, box,
    touches_border."""
    rgb = load_rgb(path)
    corners = [rgb[0, 0], rgb[0, -1], rgb[-1, 0], rgb[-1, -1]]
    background = corners[0]
    if any(numpy.abs(c - background).max() > 2 for c in corners):
        raise ValueError(f"{path}: the corners differ ({[list(c) for c in corners]}): "
                         "no uniform background to measure against")
    mask = numpy.abs(rgb - background).max(axis=2) > threshold
    silhouette = largest_component(mask)
    area = int(silhouette.sum())
    if area < 20:
        raise ValueError(f"{path}: no silhouette ({area} pixels differ from the background)")
    ys, xs = numpy.nonzero(silhouette)
    touches = bool(ys.min() == 0 or xs.min() == 0 or ys.max() == rgb.shape[0] - 1 or
                   xs.max() == rgb.shape[1] - 1)
    covariance = numpy.cov(numpy.vstack([xs, ys]).astype(float))
    low, high = sorted(numpy.linalg.eigvalsh(covariance))
    width = xs.max() - xs.min() + 1
    height = ys.max() - ys.min() + 1
    return {
        "roundness": float(numpy.sqrt(high / low)),
        "ellipse_fill": float(area / (4.0 * math.pi * math.sqrt(high * low))),
        "box_ratio": float(max(width, height) / min(width, height)),
        "area": area,
        "box": (int(width), int(height)),
        "touches_border": touches,
    }


def check(path, lo, hi, threshold=40, label="silhouette"):
    """Measures, prints one line, returns None when the roundness lies in [lo, hi], else why."""
    try:
        m = measure(path, threshold)
    except (OSError, ValueError) as error:
        return str(error)
    print(f"{label} {path}: roundness (principal axes ratio) {m['roundness']:.4f}, "
          f"ellipse fill {m['ellipse_fill']:.4f}, bounding box {m['box'][0]}x{m['box'][1]} (ratio {m['box_ratio']:.4f}), "
          f"{m['area']} pixels; required in [{lo}, {hi}]", flush=True)
    if m["touches_border"]:
        return f"{path}: the silhouette touches the image border (cut off)"
    if abs(m["ellipse_fill"] - 1.0) > 0.02:
        return f"{path}: the silhouette is not an ellipse (ellipse fill {m['ellipse_fill']:.4f})"
    if not lo <= m["roundness"] <= hi:
        return f"{path}: roundness {m['roundness']:.4f} outside [{lo}, {hi}]"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("image")
    parser.add_argument("--min", type=float, default=0.0)
    parser.add_argument("--max", type=float, default=float("inf"))
    parser.add_argument("--threshold", type=int, default=40)
    args = parser.parse_args()
    why = check(args.image, args.min, args.max, args.threshold)
    if why:
        sys.exit(f"ERROR: {why}")


if __name__ == "__main__":
    main()
