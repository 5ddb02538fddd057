"""The image comparison of the ParaView plugin's checks, in one place: read a PNG, count the
pixels that show the scene, and the two differences issue 17 bounds (run by /usr/bin/python3
with Debian's VTK 9.1, not by pvbatch). Used by medvis_pvbatch_test.py (ctest) and
bench/paraview_parity.py (the measurements).
"""

import numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

# Issue 17's bounds for N ranks against the reference, in 8-bit steps: the largest channel
# difference and the mean over every channel of every pixel.
BOUND_MAX = 2.0
BOUND_MEAN = 0.02


def read(path, alpha=False):
    """The PNG's RGB (with alpha: RGBA) as float64, rows bottom up (VTK's order)."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(h, w, -1)[:, :, :4 if alpha else 3].astype(numpy.float64)


def volume_pixels(image):
    """Pixels brighter than 8/255 in some channel (the background is black)."""
    return int(numpy.count_nonzero(image.max(axis=2) > 8))


def difference(image, reference, beyond=BOUND_MAX):
    """(largest, mean, pixels whose largest channel difference exceeds `beyond`)."""
    d = numpy.abs(image - reference)
    return float(d.max()), float(d.mean()), int(numpy.count_nonzero(d.max(axis=2) > beyond))


# Compositing the ranks' 8-bit premultiplied RGBA pictures (float64 arrays of 0..255, rows bottom
# up), front to back in visibility order, with one of three arithmetics:
#   "round"  exact "over", rounded to 8 bits after each step: an ideal 8-bit compositor (what
#            the plugin's *-pieces tests assert on)
#   "icet"   IceT's own (ICET_BLEND_UBYTE in IceT 2.x, which ParaView 5.11 uses for colour
#            unless it renders values): back * (255 - front alpha) / 255 in integer division,
#            plus front. The division truncates, so each step loses half a step on average.
#   "float"  exact "over" without rounding in between (rounded once at the end by the caller)
ARITHMETICS = ("round", "icet", "float")


def over(front, back, arithmetic):
    """`front` over `back` (both premultiplied RGBA in 8-bit steps)."""
    if arithmetic == "icet":
        return numpy.floor(back * (255.0 - front[:, :, 3:4]) / 255.0) + front
    blended = front + (1.0 - front[:, :, 3:4] / 255.0) * back
    return numpy.round(blended) if arithmetic == "round" else blended


def composite(pictures, arithmetic="round"):
    """The pictures (nearest first) composited front to back, one after another; RGBA."""
    result = pictures[0]
    for picture in pictures[1:]:
        result = over(result, picture, arithmetic)
    return numpy.round(result) if arithmetic == "float" else result


def quantisation_alone(pictures, arithmetic="round", trials=8, seed=1):
    """What 8-bit quantisation alone makes of these pictures, as a mean difference: each
    picture's unknown exact values are taken as its 8-bit values plus a uniform (-0.5, 0.5)
    (0 stays 0: a rank that drew nothing there), the exact values composited in float and
    rounded once stand in for the one-rank picture, the rounded values composited with
    `arithmetic` for the N-rank one. Their mean difference over `trials` draws, and its spread.
    If it matches the measured mean, the pieces add nothing beyond the rounding of each
    picture to 8 bits (seams, ghosts, gradients at the cuts would come on top)."""
    rng = numpy.random.default_rng(seed)
    means = []
    for _ in range(trials):
        exact = [numpy.where(p > 0, numpy.clip(p + rng.uniform(-0.5, 0.5, p.shape), 0.0, 255.0), 0.0)
                 for p in pictures]
        whole = composite(exact, "float")[:, :, :3]
        split = composite([numpy.round(e) for e in exact], arithmetic)[:, :, :3]
        means.append(float(numpy.abs(split - whole).mean()))
    return float(numpy.mean(means)), float(numpy.std(means))


def visibility_order(eye, pieces):
    """(bounds, picture) pairs of the ranks' pieces, nearest to `eye` first: a piece before its
    face neighbour on the eye's side (the pieces form a grid, so the pairwise rule orders them
    by insertion)."""
    def before(a, b):
        for axis in range(3):
            if a[0][2 * axis + 1] <= b[0][2 * axis] + 1e-6:  # a below b along axis
                return eye[axis] < a[0][2 * axis + 1]
            if b[0][2 * axis + 1] <= a[0][2 * axis] + 1e-6:
                return not eye[axis] < b[0][2 * axis + 1]
        return False
    order = []
    for piece in pieces:
        i = 0
        while i < len(order) and before(order[i], piece):
            i += 1
        order.insert(i, piece)
    return [rgba for _, rgba in order]
