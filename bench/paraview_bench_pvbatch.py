"""One row set of bench/paraview.sh, run by pvbatch on N ranks (mpiexec, under Xvfb): reads one
volume (.vti read by ParaView's XMLImageDataReader, .pvti by its XMLPImageDataReader, through
OpenDataFile; a folder: the DICOM series, by the plugin's MedVis DICOM Series Reader), draws it
with "MedVis Volume" at --size x --size in each --modes in turn, and prints one JSON line per mode ("paraview-bench: {...}") with:

  read_s      rank 0's wall clock around the reader's UpdatePipeline (every rank reads its
              piece, without ghost layers)
  update_s    rank 0's wall clock around the view's Update before the mode's first frame (the
              representation asks for 2 ghost layers: the reader runs again, and each rank's
              piece with its ghosts reaches the representation)
  first_s     rank 0's wall clock around the mode's first Render then (texture upload, shader
              compile, IceT), the camera as the plugin's test scenes (front, above, left)
  frames_s    each later frame's Render, the camera turned 2 degrees about the focal point
              before each (so that nothing is cached); rank 0's clock, which includes IceT's
              compositing and the gather of the image on rank 0
  hwm_mib     every rank's VmHWM (/proc/self/status) after the mode's frames: the peak
              resident memory of the process so far (read, pipeline copies, the texture that
              llvmpipe keeps in system memory, IceT's buffers)
  read_cpu_s  every rank's CPU time (user + system, all its threads: /proc/self/stat) spent
              between the empty view's first render and the end of the read: the reader's
              work on that rank (decoding, for the DICOM series), which rank 0's wall clock
              (read_s) cannot show for the other ranks
  rss_mib     every rank's VmRSS then; start_hwm_mib, context_hwm_mib, read_hwm_mib: VmHWM
              at the start, after the empty view's first render (window, GL context, IceT),
              after the read
and last a line "paraview-bench-extents: [...]": each rank's extent of the data as ParaView
splits it, with the ghost layers (a ProgrammableFilter on the reader, after the measurements),
and a line "paraview-bench-decoded: [...]": the slices each rank's MedVis DICOM reader decoded
for that piece (its field data array NumberOfDecodedSlices; -1 for other readers).
--slab-pieces 0 reads the DICOM series with the reader's SlabPieces off (ParaView's block split:
every rank decodes every slice and keeps its rectangle; the default 1 is the proxy's default,
a slab of whole slices per rank).

Each rank's numbers come from a ProgrammableSource whose script runs on every rank (pvbatch's
satellites run it too) and writes them to --outdir/status-rank<r>.txt; rank 0 reads the files.
The CT look and MIP's grey ramp are those of Plugins/ParaView/Testing/medvis_pvbatch_scene.py;
the sample distance is the representation's default (the smallest voxel spacing).
"""

import argparse
import builtins
import json
import os
import statistics
import sys
import time

# As medvis_pvbatch_scene.py: PYTHONPATH's folders before Debian's VTK 9.1.
sys.path[:0] = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]

import paraview.simple as simple  # noqa: E402
from paraview import servermanager  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--file", required=True)
parser.add_argument("--size", type=int, default=400)
parser.add_argument("--frames", type=int, default=4, help="frames after the first")
parser.add_argument("--modes", nargs="+", default=["composite", "mip"])
parser.add_argument("--outdir", required=True)
parser.add_argument("--image", help="save the last frame of each mode as IMAGE-<mode>.png")
parser.add_argument("--slab-pieces", type=int, choices=(0, 1), default=1,
                    help="the DICOM reader's SlabPieces (see above)")
args = parser.parse_args()
os.makedirs(args.outdir, exist_ok=True)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

STATUS_SCRIPT = """
import os
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
fields = {}
for line in open("/proc/self/status"):
    key, _, value = line.partition(":")
    if key in ("VmHWM", "VmRSS"):
        fields[key] = int(value.split()[0]) / 1024.0
# CPU time of the process so far (utime + stime, fields 14 and 15 of /proc/self/stat; the name
# in field 2 may hold spaces, so count from its closing parenthesis).
stat = open("/proc/self/stat").read().rsplit(")", 1)[1].split()
cpu = (int(stat[11]) + int(stat[12])) / float(os.sysconf("SC_CLK_TCK"))
path = os.path.join(%r, "status-rank%%d.txt" %% rank)
with open(path + ".part", "w") as f:
    f.write("%%.1f %%.1f %%s %%.3f\\n" %% (fields["VmHWM"], fields["VmRSS"], "%s", cpu))
os.replace(path + ".part", path)
"""
# Run on every rank by a ProgrammableFilter on the reader, after the measurements: the extent
# of the piece ParaView gives each rank (the reader's output as the representation asked for
# it, with its ghost layers: the filter's own request, without ghosts, needs no new read).
EXTENT_SCRIPT = """
import os
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
data = self.GetInputDataObject(0, 0)
decoded = data.GetFieldData().GetArray("NumberOfDecodedSlices")
values = list(data.GetExtent()) + [int(decoded.GetTuple1(0)) if decoded else -1]
with open(os.path.join(%r, "extent-rank%%d.txt" %% rank), "w") as f:
    f.write(" ".join(str(v) for v in values) + "\\n")
"""
status_source = None
status_count = [0]


def rank_status():
    """Every rank's (VmHWM, VmRSS) in MiB, now: the ProgrammableSource runs on every rank."""
    global status_source
    status_count[0] += 1
    tag = "call%d" % status_count[0]
    for r in range(ranks):
        path = os.path.join(args.outdir, "status-rank%d.txt" % r)
        if os.path.exists(path):
            os.remove(path)
    script = STATUS_SCRIPT % (args.outdir, tag)
    if status_source is None:
        status_source = simple.ProgrammableSource(OutputDataSetType="vtkPolyData", Script=script)
    else:
        status_source.Script = script
    status_source.UpdatePipeline()
    hwm, rss, cpu = [], [], []
    for r in range(ranks):
        path = os.path.join(args.outdir, "status-rank%d.txt" % r)
        deadline = time.time() + 10
        while not os.path.exists(path) and time.time() < deadline:
            time.sleep(0.05)
        values = open(path).read().split()
        if values[2] != tag:
            raise RuntimeError("rank %d's status is stale" % r)
        hwm.append(float(values[0]))
        rss.append(float(values[1]))
        cpu.append(float(values[3]))
    return hwm, rss, cpu


def main():
    """The run (in a function: the ProgrammableSource's script runs in this interpreter's
    __main__ namespace on rank 0 and star-imports numpy's names there, max and half among
    them; the builtins are named explicitly for the same reason)."""
    before_hwm, before_rss, _ = rank_status()
    # The view first, drawn once empty: the window, the GL context and IceT exist before the
    # data does (context_hwm_mib), so that what the data costs shows apart.
    view = simple.CreateView("RenderView")
    view.ViewSize = [args.size, args.size]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    # As the plugin's test scenes: ParaView 5.11's default FXAA off (it smooths the composited
    # picture's edges, on the IceT path only).
    view.UseFXAA = 0
    simple.Render(view)
    context_hwm, _, context_cpu = rank_status()
    if os.path.isdir(args.file):
        reader = servermanager.sources.MedVisDICOMSeriesReader(DirectoryName=args.file,
                                                               SlabPieces=args.slab_pieces)
    else:
        reader = simple.OpenDataFile(args.file)
    began = time.perf_counter()
    reader.UpdatePipeline()
    read_s = time.perf_counter() - began
    read_hwm, read_rss, read_cpu = rank_status()
    read_cpu_s = [builtins.round(b - a, 3) for a, b in zip(context_cpu, read_cpu)]
    information = reader.GetDataInformation().DataInformation
    array = reader.PointData.keys()[0]  # HU: "HU" in the .vti files, "DICOMImage" from DICOM
    bounds, extent = information.GetBounds(), information.GetExtent()
    centre = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
    half = 0.5 * builtins.max(bounds[2 * i + 1] - bounds[2 * i] for i in range(3))

    display = simple.Show(reader, view)
    display.SetRepresentationType("MedVis Volume")
    simple.ColorBy(display, ("POINTS", array))
    lut = simple.GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    pwf = simple.GetOpacityTransferFunction(array)
    display.ScalarOpacityUnitDistance = 2.0
    simple._DisableFirstRenderCameraReset()
    print("paraview-bench: ranks %d, file %s, extent %s, read %.2f s"
          % (ranks, args.file, list(extent), read_s), flush=True)

    for mode in args.modes:
        if mode == "mip":
            lut.RGBPoints = [-1000.0, 0.0, 0.0, 0.0, 1000.0, 1.0, 1.0, 1.0]
            pwf.Points = [-1000.0, 1.0, 0.5, 0.0, 1000.0, 1.0, 0.5, 0.0]
            display.MedVisBlendMode = "Maximum Intensity"
        else:
            lut.RGBPoints = [-1000, 0.0, 0.0, 0.0, -200, 0.55, 0.25, 0.15, 60, 0.85, 0.45, 0.35,
                             300, 0.95, 0.9, 0.8, 1000, 1.0, 1.0, 0.95]
            pwf.Points = [-1000, 0.0, 0.5, 0.0, -200, 0.0, 0.5, 0.0, 20, 0.004, 0.5, 0.0,
                          75, 0.006, 0.5, 0.0, 100, 0.0, 0.5, 0.0, 400, 0.02, 0.5, 0.0,
                          1000, 0.15, 0.5, 0.0]
            display.MedVisBlendMode = "Composite"
        lut.ScalarRangeInitialized = 1
        pwf.ScalarRangeInitialized = 1
        view.CameraFocalPoint = centre
        view.CameraPosition = [centre[0] - 2.2 * half, centre[1] - 3.6 * half, centre[2] + 1.4 * half]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        view.CameraViewAngle = 30.0
        view.ResetCamera()
        # The representations' update (each rank's piece with its ghost layers delivered to
        # the representation), then the first draw (texture upload, shader build, IceT).
        began = time.perf_counter()
        view.Update()
        update_s = time.perf_counter() - began
        began = time.perf_counter()
        simple.Render(view)
        first_s = time.perf_counter() - began
        frames = []
        for _ in range(args.frames):
            view.GetActiveCamera().Azimuth(2.0)
            began = time.perf_counter()
            simple.Render(view)
            frames.append(time.perf_counter() - began)
        if args.image:
            simple.SaveScreenshot("%s-%s.png" % (args.image, mode), view,
                                  ImageResolution=[args.size, args.size])
        hwm, rss, _ = rank_status()
        print("paraview-bench: " + json.dumps({
            "ranks": ranks, "file": os.path.basename(args.file), "mode": mode, "size": args.size,
            "extent": list(extent), "read_s": builtins.round(read_s, 3),
            "update_s": builtins.round(update_s, 3), "first_s": builtins.round(first_s, 3),
            "frames_s": [builtins.round(f, 3) for f in frames],
            "median_s": builtins.round(statistics.median(frames), 3) if frames else None,
            "start_hwm_mib": before_hwm, "context_hwm_mib": context_hwm,
            "read_hwm_mib": read_hwm, "hwm_mib": hwm, "rss_mib": rss, "read_cpu_s": read_cpu_s}),
            flush=True)

    simple.Hide(reader, view)
    paths = [os.path.join(args.outdir, "extent-rank%d.txt" % r) for r in range(ranks)]
    for path in paths:
        if os.path.exists(path):
            os.remove(path)
    probe = simple.ProgrammableFilter(Input=reader, Script=EXTENT_SCRIPT % args.outdir)
    probe.UpdatePipeline()
    deadline = time.time() + 10
    while not builtins.all(os.path.exists(p) for p in paths) and time.time() < deadline:
        time.sleep(0.05)
    values = [[int(v) for v in open(p).read().split()] if os.path.exists(p) else None
              for p in paths]
    print("paraview-bench-extents: " + json.dumps([v[:6] if v else None for v in values]),
          flush=True)
    print("paraview-bench-decoded: " + json.dumps([v[6] if v else None for v in values]),
          flush=True)


main()
print("paraview-bench: done", flush=True)
