"""Writes the small volumes the file-input tests of medvis-render read: the head phantom (32^3,
int16 HU) as .vti, .mha and .nhdr (+ raw), a corrupt .mha, and per format one file with a
corrupted header and one with a truncated payload (bad-header.*, truncated.*).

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

    # One corrupted header field and one truncated payload per format (each refused with exit
    # code 5 and a message; several of these crash or hang VTK 9.1's own readers).
    def read(name):
        with open(os.path.join(out, name), "rb") as f:
            return f.read()

    def write(name, data):
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)

    def corrupt(data, old, new):
        assert old in data, old
        return data.replace(old, new, 1)

    vti, mha, nhdr = read("phantom.vti"), read("phantom.mha"), read("phantom.nhdr")
    write("bad-header.vti", corrupt(vti, b'WholeExtent="0 31 0 31 0 31"', b'WholeExtent="0 63 0 31 0 31"'))
    write("bad-header.mha", corrupt(mha, b"DimSize = 32 32 32", b"DimSize = 32 32"))
    write("bad-header.nhdr", corrupt(nhdr, b"data file: phantom.raw", b"data file: %s%s%n 1 3 1"))
    write("truncated.vti", vti[:len(vti) * 2 // 3])
    write("truncated.mha", mha[:len(mha) * 2 // 3])
    write("truncated.raw", read("phantom.raw")[:1000])
    write("truncated.nhdr", corrupt(nhdr, b"data file: phantom.raw", b"data file: truncated.raw"))
    # A label map of the phantom for --labels (as Slicer writes one: an unsigned char NRRD with
    # the volume's geometry): 1 bone (HU > 300), 2 soft tissue (0 < HU <= 300), 0 elsewhere;
    # the same as .vti, and one on another box (refused).
    import numpy
    hu = vtk_to_numpy(image.GetPointData().GetScalars())
    labels = numpy.where(hu > 300, 1, numpy.where(hu > 0, 2, 0)).astype("u1")
    with open(os.path.join(out, "phantom-labels.raw"), "wb") as f:
        f.write(labels.tobytes())
    with open(os.path.join(out, "phantom-labels.nhdr"), "w") as f:
        f.write("NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 32 32 32\n"
                "encoding: raw\nspace: left-posterior-superior\n"
                f"space directions: ({spacing[0]},0,0) (0,{spacing[1]},0) (0,0,{spacing[2]})\n"
                f"space origin: ({origin[0]},{origin[1]},{origin[2]})\n"
                "data file: phantom-labels.raw\n")
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    label_image = vtkImageData()
    label_image.CopyStructure(image)
    array = numpy_to_vtk(labels, deep=True)
    array.SetName("labels")
    label_image.GetPointData().SetScalars(array)
    for name, shift in (("phantom-labels.vti", 0.0), ("labels-shifted.vti", 20.0)):
        label_image.SetOrigin(origin[0] + shift, origin[1], origin[2])
        xml = vtkXMLImageDataWriter()
        xml.SetFileName(os.path.join(out, name))
        xml.SetInputData(label_image)
        assert xml.Write() == 1
    print("wrote the test volumes in", out)


if __name__ == "__main__":
    main()
