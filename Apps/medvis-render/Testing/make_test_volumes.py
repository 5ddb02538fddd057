"""Writes the small volumes the file-input tests of medvis-render read: the head phantom (32^3,
int16 HU) as .vti, .mha and .nhdr (+ raw), and a corrupt .mha.

    make_test_volumes.py OUTDIR
"""
import os
import sys

from vtkmodules.vtkIOImage import vtkMetaImageWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from medvis import vtkMedVisHeadPhantomSource


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    phantom = vtkMedVisHeadPhantomSource()
    phantom.SetDimensions(32, 32, 32)
    phantom.SetSupersampling(1)
    phantom.Update()
    image = phantom.GetOutput()

    xml = vtkXMLImageDataWriter()
    xml.SetFileName(os.path.join(out, "phantom.vti"))
    xml.SetInputData(image)
    assert xml.Write() == 1
    meta = vtkMetaImageWriter()
    meta.SetFileName(os.path.join(out, "phantom.mha"))
    meta.SetCompression(False)
    meta.SetInputData(image)
    meta.Write()

    # NRRD: a detached header and raw little-endian int16 samples (VTK 9.1 has no NRRD writer).
    from vtkmodules.util.numpy_support import vtk_to_numpy
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype("<i2")
    with open(os.path.join(out, "phantom.raw"), "wb") as f:
        f.write(values.tobytes())
    spacing, origin = image.GetSpacing(), image.GetOrigin()
    with open(os.path.join(out, "phantom.nhdr"), "w") as f:
        f.write("NRRD0004\ntype: short\ndimension: 3\nsizes: 32 32 32\nendian: little\n"
                "encoding: raw\nspace: left-posterior-superior\n"
                f"space directions: ({spacing[0]},0,0) (0,{spacing[1]},0) (0,0,{spacing[2]})\n"
                f"space origin: ({origin[0]},{origin[1]},{origin[2]})\n"
                "data file: phantom.raw\n")

    with open(os.path.join(out, "corrupt.mha"), "w") as f:
        f.write("this is not a MetaImage header\n\x00\x01garbage\n")
    print("wrote the test volumes in", out)


if __name__ == "__main__":
    main()
