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
