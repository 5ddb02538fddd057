"""Whose pictures change between VTK 9.1 and 9.5 in MedVis.ShadingParityVTK's scenes (issue 18).

    render OUT_DIR     (run once with each VTK: Debian's 9.1, and pip's 9.5 through the wheel)
    compare DIR_91 DIR_95 [--report FILE.md]

`render` draws the four head-phantom scenes of TestMedVisShadingParityVTK.cxx (64^3, 100x100,
composite unshaded / shaded with VTK's defaults / shaded Ka .3 Kd .6 Ks .5 p 20, isosurface
-300 + 500) with VTK's vtkGPUVolumeRayCastMapper (1/8 voxel), with our vtkMedVisRaycastMapper and
with our vtkMedVisReferenceRaycaster (8 steps per voxel, the renderer's automatic headlight), and
writes the 8 PNGs, the 4 reference pictures (.vti, float) and the VTK version. `compare` reports, per scene, each renderer's picture on
9.5 against its picture on 9.1, and VTK's GPU mapper against the reference on each version (the
test's number). Errors in 8-bit steps over the footprint (vtkMedVisImageMetrics). Not a test:
the evidence for the version-dependent bound in TestMedVisShadingParityVTK.cxx.
"""
import argparse
import os
import sys

CASES = [  # name, blend, shade, ambient, diffuse, specular, power (as the C++ test)
    ("composite unshaded", "composite", False, 0.0, 0.0, 0.0, 1.0),
    ("composite shaded, VTK defaults", "composite", True, 0.1, 0.7, 0.2, 10.0),
    ("composite shaded, Ka .3 Kd .6 Ks .5 p 20", "composite", True, 0.3, 0.6, 0.5, 20.0),
    ("isosurface -300 + 500, shaded", "iso", True, 0.1, 0.7, 0.2, 10.0),
]
RENDERERS = ("vtk-gpu", "medvis", "reference")


def render(out):
    import medvis
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                             vtkVolumeProperty, vtkWindowToImageFilter)
    from vtkmodules.vtkRenderingVolume import vtkVolumeMapper
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (the GPU mapper's factory)
    from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper

    os.makedirs(out, exist_ok=True)
    head = medvis.vtkMedVisHeadPhantomSource()
    head.SetDimensions(64, 64, 64)
    head.Update()
    spacing = head.GetOutput().GetSpacing()
    step = 0.125 * min(spacing)
    window = vtkRenderWindow()
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(1)
    window.SetSize(100, 100)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    prop = vtkVolumeProperty()
    medvis.vtkMedVisHeadPhantomSource.ApplyCTProperty(prop)
    prop.GetIsoSurfaceValues().SetNumberOfContours(2)
    prop.GetIsoSurfaceValues().SetValue(0, -300)
    prop.GetIsoSurfaceValues().SetValue(1, 500)
    gpu = vtkGPUVolumeRayCastMapper()
    gpu.SetInputData(head.GetOutput())
    gpu.AutoAdjustSampleDistancesOff()
    gpu.SetSampleDistance(step)
    ours = medvis.vtkMedVisRaycastMapper()
    ours.SetInputData(head.GetOutput())
    volume = vtkVolume()
    volume.SetProperty(prop)
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(0.0, -1.0, 0.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.Azimuth(-35.0)
    camera.Elevation(20.0)
    renderer.ResetCamera()
    camera.Zoom(1.5)

    def grab():
        f = vtkWindowToImageFilter()
        f.SetInput(window)
        f.SetInputBufferTypeToRGB()
        f.ReadFrontBufferOff()
        f.Update()
        image = vtkImageData()
        image.DeepCopy(f.GetOutput())
        return image

    def write(image, name):
        writer = vtkPNGWriter()
        writer.SetFileName(os.path.join(out, name + ".png"))
        writer.SetInputData(image)
        writer.Write()

    for index, (name, blend, shade, ka, kd, ks, power) in enumerate(CASES):
        mode = (vtkVolumeMapper.ISOSURFACE_BLEND if blend == "iso"
                else vtkVolumeMapper.COMPOSITE_BLEND)
        prop.SetShade(1 if shade else 0)
        prop.SetAmbient(ka)
        prop.SetDiffuse(kd)
        prop.SetSpecular(ks)
        prop.SetSpecularPower(power)
        for mapper, label in ((gpu, "vtk-gpu"), (ours, "medvis")):
            mapper.SetBlendMode(mode)
            volume.SetMapper(mapper)
            window.Render()
            write(grab(), f"{index}-{label}")
        volume.SetMapper(gpu)
        window.Render()
        reference = medvis.vtkMedVisReferenceRaycaster()
        reference.SetRenderer(renderer)
        reference.SetVolume(volume)
        reference.SetStepsPerVoxel(8)
        if not reference.Render():
            sys.exit("ERROR: the reference failed")
        # (Float RGBA: kept as it is, in a .vti, not rounded into a PNG.)
        xml = vtkXMLImageDataWriter()
        xml.SetFileName(os.path.join(out, f"{index}-reference.vti"))
        xml.SetInputData(reference.GetOutput())
        xml.Write()
    with open(os.path.join(out, "version.txt"), "w") as f:
        f.write(f"VTK {vtkVersion.GetVTKVersion()}, window {window.GetClassName()}\n")
    window.Finalize()
    print(f"wrote {out} (VTK {vtkVersion.GetVTKVersion()}, {window.GetClassName()})")


def compare(old, new, report):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader

    import medvis

    def load(folder, name):
        vti = os.path.join(folder, name + ".vti")
        reader = vtkXMLImageDataReader() if os.path.isfile(vti) else vtkPNGReader()
        reader.SetFileName(vti if os.path.isfile(vti) else os.path.join(folder, name + ".png"))
        reader.Update()
        if reader.GetOutput().GetNumberOfPoints() == 0:
            sys.exit(f"ERROR: {folder}/{name} is missing")
        return reader.GetOutput()

    def diff(a, b):
        metrics = medvis.vtkMedVisImageMetrics()
        if not metrics.Compare(a, b):
            sys.exit("ERROR: images not comparable")
        return metrics.GetRMSE() * 255.0, metrics.GetMaximumError() * 255.0

    versions = [open(os.path.join(d, "version.txt")).read().strip() for d in (old, new)]
    lines = ["# TestMedVisShadingParityVTK's scenes on VTK 9.1 and 9.5: whose pictures change", "",
             f"`python3 bench/shading_vtk_versions.py`: A = {versions[0]}; B = {versions[1]}. "
             "Head phantom 64^3, 100x100; RMSE / max error in 8-bit steps over the footprint "
             "(Mesa llvmpipe).", "",
             "| scene | VTK GPU B vs A | medvis B vs A | reference B vs A | VTK GPU vs reference, A "
             "| VTK GPU vs reference, B |", "|---|---|---|---|---|---|"]
    for index, case in enumerate(CASES):
        cells = []
        for label in RENDERERS:
            rmse, worst = diff(load(new, f"{index}-{label}"), load(old, f"{index}-{label}"))
            cells.append(f"{rmse:.2f} / {worst:.0f}")
        for folder in (old, new):
            rmse, worst = diff(load(folder, f"{index}-vtk-gpu"), load(folder, f"{index}-reference"))
            cells.append(f"{rmse:.2f} / {worst:.0f}")
        lines.append(f"| {case[0]} | " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    print(text)
    if report:
        with open(report, "w") as f:
            f.write(text)


def main():
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("render")
    r.add_argument("out")
    c = sub.add_parser("compare")
    c.add_argument("old")
    c.add_argument("new")
    c.add_argument("--report")
    args = parser.parse_args()
    if args.command == "render":
        render(args.out)
    else:
        compare(args.old, args.new, args.report)


if __name__ == "__main__":
    main()
