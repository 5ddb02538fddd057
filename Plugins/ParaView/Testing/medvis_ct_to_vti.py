"""A ctest fixture of the ParaView plugin: the real CT series (shared/data/ct-wholebody-tcga-thca,
512 x 512 x 269) read by the standalone build's vtkMedVisDICOMSeriesReader, reduced by
averaging blocks of voxels (vtkImageShrink3D, --shrink X Y Z) and written as a .vti that
ParaView's own XML reader opens (run by /usr/bin/python3 with the standalone build's Python
package on PYTHONPATH; not by pvbatch, which cannot load Debian's VTK 9.1).

    medvis_ct_to_vti.py --series DIR --shrink 4 4 2 --out ct.vti

Why not our reader in the plugin: the plugin has no DICOM reader yet (it would need the
DICOMSeries module and DCMTK built into the plugin and a reader proxy XML; docs/PARAVIEW.md).
Why reduced: at full size each rank would spend most of the test uploading and stepping through
a 140 MB volume on llvmpipe. The .vti is rewritten only when the series or the options changed
(a stamp beside it), and replaced whole (written aside, then renamed).
"""

import argparse
import hashlib
import os
import sys
import time

from vtkmodules.vtkImagingCore import vtkImageShrink3D
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from medvis import vtkMedVisDICOMSeriesReader

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--series", required=True, help="the DICOM series' folder")
parser.add_argument("--shrink", type=int, nargs=3, default=[4, 4, 2], metavar=("X", "Y", "Z"))
parser.add_argument("--out", required=True)
args = parser.parse_args()

if not os.path.isdir(args.series):
    sys.exit("medvis-ct-to-vti: FAILED: no DICOM series in %s" % args.series)
files = sorted(os.listdir(args.series))
stamp = hashlib.sha256(repr((files, [os.path.getsize(os.path.join(args.series, f)) for f in files],
                             args.shrink)).encode()).hexdigest()
if os.path.exists(args.out) and os.path.exists(args.out + ".stamp") and \
        open(args.out + ".stamp").read() == stamp:
    print("medvis-ct-to-vti: %s is up to date" % args.out)
    print("medvis-ct-to-vti: passed")
    sys.exit(0)

started = time.time()
reader = vtkMedVisDICOMSeriesReader()
reader.SetDirectoryName(args.series)
reader.Update()
image = reader.GetOutput()
if image.GetNumberOfPoints() == 0 or image.GetPointData().GetScalars() is None:
    sys.exit("medvis-ct-to-vti: FAILED: the reader gave no image for %s" % args.series)
shrink = vtkImageShrink3D()
shrink.SetInputData(image)
shrink.SetShrinkFactors(*args.shrink)
shrink.AveragingOn()
shrink.Update()
reduced = shrink.GetOutput()
reduced.GetPointData().GetScalars().SetName("HU")
writer = vtkXMLImageDataWriter()
writer.SetInputData(reduced)
writer.SetFileName(args.out + ".part.vti")
writer.SetDataModeToAppended()
writer.EncodeAppendedDataOff()
if not writer.Write():
    sys.exit("medvis-ct-to-vti: FAILED to write %s" % args.out)
os.replace(args.out + ".part.vti", args.out)
with open(args.out + ".stamp", "w") as f:
    f.write(stamp)
print("medvis-ct-to-vti: %s %s -> %s, spacing %s, range %s, %.1f s"
      % (args.series, image.GetDimensions(), reduced.GetDimensions(),
         tuple(round(s, 3) for s in reduced.GetSpacing()),
         reduced.GetPointData().GetScalars().GetRange(), time.time() - started))
print("medvis-ct-to-vti: passed")
