"""The volumes bench/paraview.sh renders (issue 17's benchmark): the whole-body CT at full
resolution (512 x 512 x 269, 16-bit HU, read by the standalone build's
vtkMedVisDICOMSeriesReader) and the same tiled 4 times along z (512 x 512 x 1076), each as one
.vti and as .pvti files with one piece per rank for 2 and 4 ranks (pieces = the extents
ParaView's pipeline asks each rank for: vtkExtentTranslator's block split, which
vtkXMLPImageDataReader can then serve from one file per rank plus its neighbours' ghost
layers). Run by /usr/bin/python3 with the build's Python package on PYTHONPATH (not by pvbatch:
Debian's VTK 9.1 cannot load there); written into --outdir (under build/, never the repository),
and only when missing or when the series changed (a stamp file).

    paraview_bench_data.py --series DIR --outdir build/bench-paraview
"""

import argparse
import hashlib
import os
import sys
import time

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkExtentTranslator
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from medvis import vtkMedVisDICOMSeriesReader

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--series", required=True)
parser.add_argument("--outdir", required=True)
parser.add_argument("--ranks", type=int, nargs="+", default=[2, 4])
parser.add_argument("--tiles", type=int, default=4)
args = parser.parse_args()
os.makedirs(args.outdir, exist_ok=True)

files = sorted(os.listdir(args.series))
stamp = hashlib.sha256(repr((files, [os.path.getsize(os.path.join(args.series, f)) for f in files],
                             args.ranks, args.tiles, 3)).encode()).hexdigest()
stamp_path = os.path.join(args.outdir, "stamp")
if os.path.exists(stamp_path) and open(stamp_path).read() == stamp:
    print("paraview-bench-data: %s is up to date" % args.outdir)
    sys.exit(0)
if os.path.exists(stamp_path):
    os.remove(stamp_path)

TYPES = {"int16": "Int16", "uint16": "UInt16", "float32": "Float32", "int32": "Int32"}


def write_vti(image, path):
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.SetCompressorTypeToNone()  # raw: a reader can seek to the rows of its extent
    if not writer.Write():
        sys.exit("paraview-bench-data: FAILED to write %s" % path)


def write_pvti(image, path, pieces):
    """`path` (.pvti) and one .vti per piece beside it: the pieces' extents as
    vtkExtentTranslator's block mode splits the whole extent for `pieces` ranks (0 ghosts;
    neighbouring pieces share one point plane, as VTK's own pieces)."""
    whole = image.GetExtent()
    stem = os.path.splitext(os.path.basename(path))[0]
    entries = []
    for piece in range(pieces):
        translator = vtkExtentTranslator()
        translator.SetWholeExtent(whole)
        translator.SetNumberOfPieces(pieces)
        translator.SetPiece(piece)
        translator.SetGhostLevel(0)
        translator.SetSplitModeToBlock()
        translator.PieceToExtent()
        extent = translator.GetExtent()
        voi = vtkExtractVOI()
        voi.SetInputData(image)
        voi.SetVOI(extent)
        voi.Update()
        name = "%s_%d.vti" % (stem, piece)
        write_vti(voi.GetOutput(), os.path.join(os.path.dirname(path), name))
        entries.append('    <Piece Extent="%s" Source="%s"/>' % (" ".join(map(str, extent)), name))
    array = image.GetPointData().GetScalars()
    kind = TYPES[str(vtk_to_numpy(array).dtype)]
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n'
                '<VTKFile type="PImageData" version="1.0" byte_order="LittleEndian" '
                'header_type="UInt64">\n'
                '  <PImageData WholeExtent="%s" GhostLevel="0" Origin="%s" Spacing="%s" '
                'Direction="%s">\n'
                '    <PPointData Scalars="%s">\n'
                '      <PDataArray type="%s" Name="%s"/>\n'
                '    </PPointData>\n%s\n  </PImageData>\n</VTKFile>\n'
                % (" ".join(map(str, whole)), " ".join(repr(v) for v in image.GetOrigin()),
                   " ".join(repr(v) for v in image.GetSpacing()),
                   " ".join(repr(image.GetDirectionMatrix().GetElement(i, j))
                            for i in range(3) for j in range(3)), array.GetName(), kind,
                   array.GetName(), "\n".join(entries)))
    print("paraview-bench-data: wrote %s (%d pieces)" % (path, pieces), flush=True)


started = time.time()
reader = vtkMedVisDICOMSeriesReader()
reader.SetDirectoryName(args.series)
reader.Update()
ct = vtkImageData()
ct.DeepCopy(reader.GetOutput())
del reader
ct.GetPointData().GetScalars().SetName("HU")
print("paraview-bench-data: CT %s, spacing %s, %s, %.1f s"
      % (ct.GetDimensions(), tuple(round(s, 4) for s in ct.GetSpacing()),
         ct.GetPointData().GetScalars().GetDataTypeAsString(), time.time() - started), flush=True)

# Tiled along z: the slices repeated (one point plane each, no shared plane between copies).
nx, ny, nz = ct.GetDimensions()
values = vtk_to_numpy(ct.GetPointData().GetScalars()).reshape(nz, ny, nx)
tiled_values = numpy.ascontiguousarray(numpy.tile(values, (args.tiles, 1, 1)))
tiled = vtkImageData()
tiled.SetDimensions(nx, ny, nz * args.tiles)
tiled.SetSpacing(ct.GetSpacing())
tiled.SetOrigin(ct.GetOrigin())
tiled.SetDirectionMatrix(ct.GetDirectionMatrix())
array = numpy_to_vtk(tiled_values.reshape(-1), deep=1)
array.SetName("HU")
tiled.GetPointData().SetScalars(array)
del tiled_values

for name, image in (("ct", ct), ("ct-z%d" % args.tiles, tiled)):
    write_vti(image, os.path.join(args.outdir, name + ".vti"))
    print("paraview-bench-data: wrote %s.vti %s" % (name, image.GetDimensions()), flush=True)
    for ranks in args.ranks:
        write_pvti(image, os.path.join(args.outdir, "%s-%dpieces.pvti" % (name, ranks)), ranks)
with open(stamp_path, "w") as f:
    f.write(stamp)
print("paraview-bench-data: done in %.1f s" % (time.time() - started))
