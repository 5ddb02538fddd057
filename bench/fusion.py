"""Cost of a second input (issue 19), not a test: the real CT alone and the CT with a synthetic
PET fused over it, with vtkMedVisRaycastMapper (input 0 + overlay 1) and with VTK's
vtkGPUVolumeRayCastMapper (one input; two through vtkMultiVolume, ports 0 and 1), same scene,
camera, size and sample distance, in one process. Prints one CSV row per mapper and scene
(median and min of N frames, Render + glFinish, the camera turned 1 degree per frame, and the
median CPU time of the process per frame, which other load on a shared machine inflates less; for ours
also the work counters of one more, counted frame: rays marched, samples taken, brick look-ups
and leaps; where a frame's time goes).

The PET, derived at run time (numpy): the CT's HU block-averaged 4 x 4 x 2, sampled (nearest) at
the centres of a 4 mm grid over the CT's box placed by a registration (4 degrees about z, 3 about
x through the CT's centre, shifted (6, -4, 8) mm); uptake 0.1 below -400 HU, 0.4 to -50, 1.0 to
300, 0.6 above, plus a Gaussian hot spot (sigma 10 mm, height 8) at the soft-tissue centroid of
the 45-55% axial band. (TestMedVisRaycastOverlays derives its PET the same way in C++, with
trilinear sampling and three hot spots.)

Shaded rows (ct-shaded, ct+pet-shaded): the same scenes with every input's property shaded
(gradient lighting under the renderer's headlight, each input its own gradient and material:
Private/vtkMedVisOverlays.h), ours and VTK's (whose multi-volume shades every input with one
material: the timing, not the picture, compares).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/fusion.py \
        DATA N SIZE STEP [SCENES]

SCENES: a comma-separated subset of the rows (e.g. medvis:ct,medvis:ct+pet); all when absent.
"""
import statistics
import sys
import time

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkIOImage import vtkDICOMImageReader
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)
from vtkmodules.vtkRenderingVolume import vtkMultiVolume
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (the OpenGL implementations)
from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper

import medvis


def ct_property():
    grey = vtkColorTransferFunction()
    for x, g in [(-1024, 0.0), (-200, 0.45), (300, 0.8), (1500, 1.0)]:
        grey.AddRGBPoint(x, g, g, g)
    opacity = vtkPiecewiseFunction()
    for x, a in [(-1024, 0.0), (-300, 0.0), (0, 0.04), (300, 0.15), (1500, 0.5)]:
        opacity.AddPoint(x, a)
    p = vtkVolumeProperty()
    p.SetColor(grey)
    p.SetScalarOpacity(opacity)
    p.SetInterpolationTypeToLinear()
    p.SetScalarOpacityUnitDistance(4.0)
    return p


def pet_property():
    iron = vtkColorTransferFunction()
    for x, r, g, b in [(0, 0, 0, 0), (3, 0.8, 0, 0), (6, 1, 0.6, 0), (10, 1, 1, 0.8)]:
        iron.AddRGBPoint(x, r, g, b)
    opacity = vtkPiecewiseFunction()
    for x, a in [(0, 0.0), (1.5, 0.0), (4, 0.3), (10, 0.9)]:
        opacity.AddPoint(x, a)
    p = vtkVolumeProperty()
    p.SetColor(iron)
    p.SetScalarOpacity(opacity)
    p.SetInterpolationTypeToLinear()
    p.SetScalarOpacityUnitDistance(4.0)
    return p


def make_pet(ct, registration):
    nx, ny, nz = ct.GetDimensions()
    hu = vtk_to_numpy(ct.GetPointData().GetScalars()).astype(numpy.float32).reshape(nz, ny, nx)
    block = hu[: nz // 2 * 2, : ny // 4 * 4, : nx // 4 * 4].reshape(
        nz // 2, 2, ny // 4, 4, nx // 4, 4).mean(axis=(1, 3, 5))
    sx, sy, sz = ct.GetSpacing()
    ox, oy, oz = ct.GetOrigin()
    b = ct.GetBounds()
    dims = [int((b[2 * a + 1] - b[2 * a]) // 4.0) + 1 for a in range(3)]
    k, j, i = numpy.meshgrid(*(numpy.arange(d) for d in dims[::-1]), indexing="ij")
    points = numpy.stack([b[0] + 4.0 * i, b[2] + 4.0 * j, b[4] + 4.0 * k,
                          numpy.ones(i.shape)], axis=-1)
    m = numpy.array([[registration.GetElement(r, c) for c in range(4)] for r in range(4)])
    q = points @ m.T
    bi = numpy.rint((q[..., 0] - ox - 1.5 * sx) / (4 * sx)).astype(int)
    bj = numpy.rint((q[..., 1] - oy - 1.5 * sy) / (4 * sy)).astype(int)
    bk = numpy.rint((q[..., 2] - oz - 0.5 * sz) / (2 * sz)).astype(int)
    inside = ((bi >= 0) & (bi < block.shape[2]) & (bj >= 0) & (bj < block.shape[1]) &
              (bk >= 0) & (bk < block.shape[0]))
    values = numpy.full(i.shape, -1024.0, dtype=numpy.float32)
    values[inside] = block[bk[inside], bj[inside], bi[inside]]
    uptake = numpy.select([values < -400, values < -50, values < 300], [0.1, 0.4, 1.0], 0.6)
    tissue = (values >= -50) & (values < 300)
    band = tissue & (k >= 0.45 * (dims[2] - 1)) & (k <= 0.55 * (dims[2] - 1))
    if band.any():
        c = [axis[band].mean() for axis in (i, j, k)]
        r2 = (i - c[0]) ** 2 + (j - c[1]) ** 2 + (k - c[2]) ** 2
        uptake = uptake + tissue * 8.0 * numpy.exp(-0.5 * r2 / (10.0 / 4.0) ** 2)
    pet = vtkImageData()
    pet.SetDimensions(*dims)
    pet.SetSpacing(4.0, 4.0, 4.0)
    pet.SetOrigin(b[0], b[2], b[4])
    array = numpy_to_vtk(uptake.astype(numpy.float32).ravel(), deep=True)
    array.SetName("uptake")
    pet.GetPointData().SetScalars(array)
    return pet


def time_frames(renderer, frames, size, bounds, mapper=None):
    window = medvis.new_render_window(egl=True)
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(size, size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0.3, -1.0, 0.15)
    camera.SetViewUp(0, 0, -1)
    # On the CT's bounds for every row: resetting on the props' bounds would frame two inputs
    # (their union) smaller than one, and fewer pixels would flatter the second input's cost.
    renderer.ResetCamera(bounds)
    camera.Zoom(1.3)
    start = time.perf_counter()
    window.Render()
    window.WaitForCompletion()
    first = time.perf_counter() - start
    times = []
    cpu = []  # the process's CPU time (llvmpipe's threads too): less at the mercy of other load
    for _ in range(frames):
        camera.Azimuth(1.0)
        start = time.perf_counter()
        cpu_start = time.process_time()
        window.Render()
        window.WaitForCompletion()
        times.append(time.perf_counter() - start)
        cpu.append(time.process_time() - cpu_start)
    work = ["", "", "", ""]
    if mapper is not None:
        # One more frame, counted (not timed: the read-back stalls), the same view.
        mapper.WorkCountingOn()
        window.Render()
        window.WaitForCompletion()
        mapper.WorkCountingOff()
        work = [str(mapper.GetLastWorkCount(c)) for c in (
            mapper.WORK_RAYS, mapper.WORK_SAMPLES, mapper.WORK_BRICKS_VISITED,
            mapper.WORK_BRICKS_LEAPT)]
    window.Finalize()
    return (statistics.median(times) * 1e3, min(times) * 1e3, first * 1e3,
            statistics.median(cpu) * 1e3, work)


def shaded(p, ambient, diffuse, specular, power):
    p.ShadeOn()
    p.SetAmbient(ambient)
    p.SetDiffuse(diffuse)
    p.SetSpecular(specular)
    p.SetSpecularPower(power)
    return p


def main():
    data, frames, size, step = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
    wanted = set(sys.argv[5].split(",")) if len(sys.argv) > 5 and sys.argv[5] else None
    reader = vtkDICOMImageReader()
    reader.SetDirectoryName(data + "/ct-wholebody-tcga-thca")
    reader.Update()
    ct = reader.GetOutput()
    centre = ct.GetCenter()
    t = vtkTransform()
    t.PostMultiply()
    t.Translate(-centre[0], -centre[1], -centre[2])
    t.RotateZ(4.0)
    t.RotateX(3.0)
    t.Translate(centre[0] + 6.0, centre[1] - 4.0, centre[2] + 8.0)
    registration = t.GetMatrix()
    pet = make_pet(ct, registration)
    print("mapper,scene,inputs,size,step_mm,median_ms,min_ms,first_frame_ms,ct_dims,pet_dims,"
          "cpu_ms,rays,samples,bricks_visited,bricks_leapt")
    dims = "x".join(str(d) for d in ct.GetDimensions())
    pdims = "x".join(str(d) for d in pet.GetDimensions())

    def row(mapper_name, scene, inputs, renderer, check=None, mapper=None):
        median, fastest, first, cpu, work = time_frames(renderer, frames, size, ct.GetBounds(),
                                                        mapper)
        if check is not None:
            check()
        print(f"{mapper_name},{scene},{inputs},{size},{step:g},{median:.1f},{fastest:.1f},"
              f"{first:.1f},{dims},{pdims},{cpu:.1f},{','.join(work)}", flush=True)

    # ct-noskip: one input without empty-space skipping; ct-noproxy / ct+pet-noproxy: leaping
    # without the brick proxy (what two inputs ran until session 13); ct+pet-noskip: two inputs,
    # no skipping.
    for inputs, scene in ((1, "ct"), (1, "ct-noskip"), (1, "ct-noproxy"), (2, "ct+pet"),
                          (2, "ct+pet-noproxy"), (2, "ct+pet-noskip"), (1, "ct-shaded"),
                          (2, "ct+pet-shaded"), (1, "ct-mip"), (2, "ct+pet-mip"),
                          (2, "ct+pet-mip-noproxy")):
        if wanted is not None and "medvis:" + scene not in wanted:
            continue
        shade = scene.endswith("-shaded")
        mapper = medvis.vtkMedVisRaycastMapper()
        mapper.SetInputData(ct)
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetSampleDistance(step)
        mapper.SetEmptySpaceSkipping(not scene.endswith("-noskip"))
        mapper.SetProxyGeometry(not scene.endswith("-noproxy"))
        if "-mip" in scene:
            mapper.SetBlendModeToMaximumIntensity()
        if inputs == 2:
            mapper.SetOverlayInputData(1, pet)
            pet_look = pet_property()
            mapper.SetOverlayProperty(
                1, shaded(pet_look, 0.5, 0.6, 0.4, 30.0) if shade else pet_look)
            mapper.SetOverlayMatrix(1, registration)
            mapper.SetOverlayWindow(1, 0.0, 9.0)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        ct_look = ct_property()
        volume.SetProperty(shaded(ct_look, 0.3, 0.7, 0.2, 10.0) if shade else ct_look)
        renderer = vtkRenderer()
        renderer.AddVolume(volume)

        def drew(m=mapper):
            assert m.GetLastRenderDrew(), "ours drew nothing"
        row("medvis", scene, inputs, renderer, drew, mapper)
    # VTK's, unshaded and shaded (every vtkVolume's property shaded, the same materials as ours;
    # VTK 9.1's multi-volume lights all inputs with one material: vtkMedVisOverlays.h).
    for inputs, scene in ((1, "ct"), (2, "ct+pet"), (1, "ct-shaded"), (2, "ct+pet-shaded")):
        if wanted is not None and "vtk-gpu:" + scene not in wanted:
            continue
        shade = scene.endswith("-shaded")
        gpu = vtkGPUVolumeRayCastMapper()
        gpu.AutoAdjustSampleDistancesOff()
        gpu.SetSampleDistance(step)
        gpu.SetInputDataObject(0, ct)
        ct_volume = vtkVolume()
        ct_look = ct_property()
        ct_volume.SetProperty(shaded(ct_look, 0.3, 0.7, 0.2, 10.0) if shade else ct_look)
        renderer = vtkRenderer()
        if inputs == 1:
            ct_volume.SetMapper(gpu)
            renderer.AddVolume(ct_volume)
        else:
            # VTK's multi-volume: one vtkVolume per port, each placing its data in the world.
            gpu.SetInputDataObject(1, pet)
            pet_volume = vtkVolume()
            pet_look = pet_property()
            pet_volume.SetProperty(shaded(pet_look, 0.5, 0.6, 0.4, 30.0) if shade else pet_look)
            pet_volume.SetUserMatrix(registration)
            multi = vtkMultiVolume()
            multi.SetMapper(gpu)
            multi.SetVolume(ct_volume, 0)
            multi.SetVolume(pet_volume, 1)
            renderer.AddVolume(multi)
        row("vtk-gpu", scene, inputs, renderer)

if __name__ == "__main__":
    main()
