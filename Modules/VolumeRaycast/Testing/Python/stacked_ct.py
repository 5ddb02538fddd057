"""Issue 16, real scale, through the Python package: the shared whole-body CT stacked 8x along z.

Run by ctest (MedVis.Python.StackedCT) as `/usr/bin/python3 -m pytest stacked_ct.py` with DISPLAY
empty (the EGL window of `import medvis`, no X server) and MEDVIS_DATA_DIR pointing at the shared
data. Not named test_*.py on purpose: MedVis.Python's run of this folder leaves it out (it needs
about 3 GB of memory and half a minute); ctest names the file.

The stack (512x512x2152 int16, 1.1 GB) is built in memory with numpy and never written. It lies
beyond GL_MAX_3D_TEXTURE_SIZE (2048 on llvmpipe) along z, so vtkMedVisRaycastMapper draws it from
its brick atlas with no setting. What is checked:
- it is bricked at full resolution: every brick resident, today 2 x 2 x 9 of 256^3
  (GetResidentBrickCount, GetAtlasBrickSize, GetAtlasLevel), texture bytes within the atlas'
  overlap and padding of the voxel bytes;
- the picture is right: a parallel front view that shows the middle of copy 3 of the stack (its
  z bricks do not line up with the copies: brick faces at 256 k, copies at 269 k) equals the 1x
  CT's picture of the same view, one texture, within 1/255 (bricked against single texture, the
  bound of TestMedVisRaycastBricking), composite shaded and MIP;
- with budgets below the volume (MaximumTextureMemory 512 MiB, and 5 slots: everything at 1/2)
  its bricks are drawn at levels of their own, the texture bytes stay under the budget, and the
  image error against full resolution is printed with the bricks drawn at each level.
And issue 16's "Done when" (test_ct_four_times_beyond_the_gl_limit): the CT reduced 4x in plane
(mean of 4x4 voxels) and stacked along z to at least 4x GL_MAX_3D_TEXTURE_SIZE asked at run time
(31 copies, 128x128x8339, 273 MB, 4.07x llvmpipe's 2048), bricked with no setting, a copy in the
middle against the reduced 1x CT within 1/255 (about 20 s more).
"""
import os
from pathlib import Path

import pytest

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)

import medvis
from medvis import (vtkMedVisDICOMSeriesReader, vtkMedVisImageMetrics, vtkMedVisRaycastMapper,
                    vtkMedVisShrinkStackFilter)

DATA = Path(os.environ.get("MEDVIS_DATA_DIR", Path(__file__).resolve().parents[5] / "shared" /
                           "data"))
CT = DATA / "ct-wholebody-tcga-thca"
COPIES = 8
COPY = 3  # the copy the view shows (0-based): an interior one, bricks on both sides
SIZE = 160


class Errors:
    """The ErrorEvent messages of the mapper."""

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver(vtkCommand.ErrorEvent, self._on_error)

    @calldata_type(VTK_STRING)
    def _on_error(self, obj, event, message):
        self.messages.append(message)


def capture(window):
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGBA()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    out = vtkImageData()
    out.DeepCopy(grab.GetOutput())
    return out


def compare(test, reference):
    """(RMSE, max error) in 8-bit steps over the footprint, and the footprint's pixels."""
    metrics = vtkMedVisImageMetrics()
    assert metrics.Compare(test, reference), "the comparison did not run"
    # (The maximum error is a whole number of 8-bit steps; rounding drops the float's dust.)
    return (metrics.GetRMSE() * 255.0, round(metrics.GetMaximumError() * 255.0, 6),
            metrics.GetNumberOfFootprintPixels())


def shrink_stack(image, shrink, copies):
    """`image` reduced `shrink` times in plane (each voxel the mean of a shrink x shrink block) and
    repeated `copies` times along z, in memory (vtkMedVisShrinkStackFilter, as the C++ tests and
    medvis-render do)."""
    stacker = vtkMedVisShrinkStackFilter()
    stacker.SetInputData(image)
    stacker.SetShrinkFactor(shrink)
    stacker.SetCopies(copies)
    stacker.Update()
    out = stacker.GetOutput()
    assert out.GetNumberOfPoints() > 0, "vtkMedVisShrinkStackFilter produced nothing"
    return out


def bone_property(shaded):
    color = vtkColorTransferFunction()
    color.AddRGBPoint(-1024.0, 0.0, 0.0, 0.0)
    color.AddRGBPoint(100.0, 0.75, 0.35, 0.25)
    color.AddRGBPoint(400.0, 0.95, 0.85, 0.7)
    color.AddRGBPoint(3071.0, 1.0, 1.0, 0.95)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(-1024.0, 0.0)
    opacity.AddPoint(100.0, 0.0)
    opacity.AddPoint(400.0, 0.4)
    opacity.AddPoint(3071.0, 0.8)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(2.5)
    if shaded:
        prop.ShadeOn()
        prop.SetAmbient(0.3)
        prop.SetDiffuse(0.7)
        prop.SetSpecular(0.2)
    return prop


def grey_property():
    color = vtkColorTransferFunction()
    color.AddRGBPoint(-1024.0, 0.0, 0.0, 0.0)
    color.AddRGBPoint(2000.0, 1.0, 1.0, 1.0)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(-1024.0, 1.0)
    opacity.AddPoint(3071.0, 1.0)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    return prop


class View:
    """One volume in its own renderer of `window`, seen from the front (anterior, -y) with a
    parallel projection centred on world z `z_centre`, 90% of one copy's height in view."""

    def __init__(self, window, image, prop, blend, centre_index, half_height):
        self.mapper = vtkMedVisRaycastMapper()
        self.errors = Errors(self.mapper)
        self.mapper.SetInputData(image)
        self.mapper.SetBlendMode(blend)
        self.mapper.AutoAdjustSampleDistancesOff()
        self.mapper.LockSampleDistanceToInputSpacingOff()
        self.mapper.SetSampleDistance(0.977)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        centre = [0.0, 0.0, 0.0]
        image.TransformContinuousIndexToPhysicalPoint(centre_index, centre)
        camera = self.renderer.GetActiveCamera()
        camera.ParallelProjectionOn()
        camera.SetFocalPoint(centre)
        camera.SetPosition(centre[0], centre[1] - 2000.0, centre[2])
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.SetParallelScale(0.9 * half_height)
        camera.SetClippingRange(1000.0, 3000.0)
        self.window = window

    def render(self):
        # Only this view's renderer draws. (Removing a renderer from the window would release
        # its volume's textures, and with them the counters read after the frame.)
        if not self.window.HasRenderer(self.renderer):
            self.window.AddRenderer(self.renderer)
        renderers = self.window.GetRenderers()
        renderers.InitTraversal()
        for _ in range(renderers.GetNumberOfItems()):
            other = renderers.GetNextItem()
            other.SetDraw(1 if other is self.renderer else 0)
        self.window.Render()
        return capture(self.window)

    def close(self):
        self.mapper.ReleaseGraphicsResources(self.window)
        self.window.RemoveRenderer(self.renderer)


@pytest.fixture(scope="module")
def ct():
    if not CT.is_dir():
        pytest.skip(f"the CT is missing at {CT} (set MEDVIS_DATA_DIR)")
    reader = vtkMedVisDICOMSeriesReader()
    reader.SetDirectoryName(str(CT))
    reader.Update()
    image = vtkImageData()
    image.ShallowCopy(reader.GetOutput())
    assert image.GetDimensions() == (512, 512, 269)
    return image


@pytest.fixture(scope="module")
def window():
    win = medvis.new_render_window(offscreen=True, size=(SIZE, SIZE))
    win.SetMultiSamples(0)
    yield win
    win.Finalize()


def test_stacked_ct_is_bricked_and_equals_one_copy(ct, window):
    # (Ours on VTK 9.1, VTK's own on 9.4+.)
    assert medvis.is_headless() and window.GetClassName() in (
        "vtkMedVisEGLRenderWindow", "vtkEGLRenderWindow"), \
        "DISPLAY must be empty: the test renders through the EGL window"
    stack = shrink_stack(ct, 1, COPIES)
    nx, ny, nz = stack.GetDimensions()
    assert (nx, ny, nz) == (512, 512, 269 * COPIES)
    voxel_bytes = nx * ny * nz * 2
    spacing = ct.GetSpacing()
    # The middle of copy COPY in the stack, and the middle of the 1x CT (volume index).
    copy_height = (269 - 1) * spacing[2]
    middle = 0.5 * (269 - 1)
    index_copy = (255.5, 255.5, COPY * 269 + middle)
    index_one = (255.5, 255.5, middle)
    direction = [ct.GetDirectionMatrix().GetElement(i, j) for i in range(3) for j in range(3)]
    assert direction == [1, 0, 0, 0, 1, 0, 0, 0, 1], "the view assumes an axis-aligned CT"
    # The views: the copy's middle 90% (half of 0.9 of its height), the full width in view.
    half = 0.5 * copy_height
    cases = [("composite shaded", lambda: bone_property(True), 0),
             ("MIP", grey_property, 1)]
    for name, make_property, blend in cases:
        stacked = View(window, stack, make_property(), blend, index_copy, half)
        shot = stacked.render()
        mapper = stacked.mapper
        assert not stacked.errors.messages, stacked.errors.messages
        assert mapper.GetLastRenderDrew(), f"{name}: the stack did not draw"
        bricks, brick, level = (mapper.GetResidentBrickCount(), mapper.GetAtlasBrickSize(),
                                mapper.GetAtlasLevel())
        texture_bytes = mapper.GetVolumeTextureBytes()
        print(f"{name}: 512x512x{nz} ({voxel_bytes} voxel bytes): {bricks} bricks of {brick}^3 "
              f"at level 1/{level}, {texture_bytes} texture bytes "
              f"({texture_bytes / voxel_bytes:.3f} of the voxel bytes)")
        # Today 2 x 2 x 9 bricks of 256^3 (the mapper's default size), every one resident.
        assert brick > 0 and level == 1, "not bricked at full resolution"
        expect = -(-nx // brick) * -(-ny // brick) * -(-nz // brick)
        assert bricks == expect, f"{bricks} bricks resident, {expect} expected"
        # The atlas' slots of (N + 1)^3 texels and the page table: at most the overlap and the
        # partial bricks' padding more than the voxels.
        assert voxel_bytes < texture_bytes <= expect * ((brick + 1) ** 3 * 2 + 16) + 4096

        one = View(window, ct, make_property(), blend, index_one, half)
        single = one.render()
        assert not one.errors.messages, one.errors.messages
        assert one.mapper.GetResidentBrickCount() == 0, "the 1x CT should be one texture"
        rmse, worst, footprint = compare(shot, single)
        print(f"{name}: copy {COPY} of the 8x stack against the 1x CT: RMSE {rmse:.3f}/255, "
              f"max {worst:.0f}/255 over {footprint} px")
        assert footprint > 0.3 * SIZE * SIZE, f"{name}: the picture is (nearly) empty"
        assert worst <= 1.0, f"{name}: the stack's copy differs from the CT by {worst}/255"

        if blend == 0:
            # Over the budget: a level per brick, the texture under the budget, the error
            # printed. 512 MiB holds 15 slots of 257^3 int16: the bricks in view go to full
            # resolution, the rest 1/2. 5 slots (the 5 bricks of level 1/2 and the page table)
            # draw everything at 1/2: the coarse level's own error (session 8's min-or-max rule
            # gave RMSE 53/255, max 177 at 1/2 everywhere).
            slot = 257 ** 3 * 2
            pages = expect * 16
            for budget, pure in ((512 * 1024 * 1024, False), (5 * slot + pages, True)):
                mapper.SetMaximumTextureMemory(budget)
                coarse = stacked.render()
                assert not stacked.errors.messages, stacked.errors.messages
                assert mapper.GetLastRenderDrew()
                level, texture_bytes = mapper.GetAtlasLevel(), mapper.GetVolumeTextureBytes()
                rmse, worst, footprint = compare(coarse, shot)
                drawn = ", ".join(f"{mapper.GetDrawnBrickCountAtLevel(s)} at 1/{s}"
                                  for s in (1, 2, 4, 8))
                print(f"{name}, budget {budget} bytes: level 1/{level}, "
                      f"{mapper.GetResidentBrickCount()} bricks ({drawn}), "
                      f"{texture_bytes} texture bytes; "
                      f"against full resolution RMSE {rmse:.2f}/255, max {worst:.0f}/255")
                assert level >= 2
                assert 0 < texture_bytes <= budget
                if pure:
                    assert mapper.GetDrawnBrickCountAtLevel(1) == 0
                    assert mapper.GetDrawnBrickCountAtLevel(2) == 5
        stacked.close()
        one.close()


def test_ct_four_times_beyond_the_gl_limit(ct, window):
    """Issue 16's "Done when": a real volume 4x beyond GL_MAX_3D_TEXTURE_SIZE (asked at run time)
    with no setting. The CT reduced 4x in plane (mean of 4x4 voxels: 128x128) and stacked along z
    to whole copies of at least 4x the limit (31 copies, 128x128x8339, 273 MB on llvmpipe), in
    memory. Bricked at full resolution (every brick resident for MIP; texture bytes within the
    atlas' overlap of the voxel bytes), and a copy in the middle equals the reduced 1x CT's
    picture of the same view (one texture) within 1/255, composite shaded and MIP."""
    from vtkmodules.vtkRenderingOpenGL2 import vtkTextureObject
    reduced = shrink_stack(ct, 4, 1)
    nx, ny, nz1 = reduced.GetDimensions()
    # A first frame for a context to ask the limit of: the reduced CT, one texture.
    spacing = reduced.GetSpacing()
    middle = 0.5 * (nz1 - 1)
    half = 0.5 * (nz1 - 1) * spacing[2]
    probe = View(window, reduced, bone_property(False), 0, (63.5, 63.5, middle), half)
    probe.render()
    assert probe.mapper.GetLastRenderDrew() and not probe.errors.messages
    limit = vtkTextureObject.GetMaximumTextureSize3D(window)
    probe.close()
    copies = -(-4 * limit // nz1)
    nz = copies * nz1
    if nz > 1 << 16:
        pytest.skip(f"GL_MAX_3D_TEXTURE_SIZE = {limit}: 4x that is beyond the 2^16 voxels an axis "
                    "of the atlas may have")
    stack = shrink_stack(reduced, 1, copies)
    voxel_bytes = nx * ny * nz * 2
    print(f"GL_MAX_3D_TEXTURE_SIZE = {limit}: the CT reduced to {nx}x{ny}x{nz1}, stacked "
          f"{copies}x: {nx}x{ny}x{nz} ({nz / limit:.2f}x the limit, {voxel_bytes} voxel bytes)")
    assert nz >= 4 * limit
    copy = copies // 2
    cases = [("composite shaded", lambda: bone_property(True), 0), ("MIP", grey_property, 1)]
    for name, make_property, blend in cases:
        stacked = View(window, stack, make_property(), blend, (63.5, 63.5, copy * nz1 + middle),
                       half)
        shot = stacked.render()
        mapper = stacked.mapper
        assert not stacked.errors.messages, stacked.errors.messages
        assert mapper.GetLastRenderDrew(), f"{name}: the stack did not draw"
        bricks, brick, level = (mapper.GetResidentBrickCount(), mapper.GetAtlasBrickSize(),
                                mapper.GetAtlasLevel())
        texture_bytes = mapper.GetVolumeTextureBytes()
        print(f"4x beyond, {name}: {bricks} bricks of {brick}^3 at level 1/{level}, "
              f"{texture_bytes} texture bytes ({texture_bytes / voxel_bytes:.3f} of the voxels)")
        assert brick == min(256, limit - 1) and level == 1, "not bricked at full resolution"
        expect = -(-nz // brick)  # one brick across x and y (128 < 256)
        assert 0 < bricks <= expect and (blend != 1 or bricks == expect), \
            f"{bricks} bricks resident, {expect} expected"
        assert 0 < texture_bytes <= expect * ((nx + 1) * (ny + 1) * (brick + 1) * 2 + 16)
        one = View(window, reduced, make_property(), blend, (63.5, 63.5, middle), half)
        single = one.render()
        assert not one.errors.messages, one.errors.messages
        assert one.mapper.GetResidentBrickCount() == 0, "the reduced CT should be one texture"
        rmse, worst, footprint = compare(shot, single)
        print(f"4x beyond, {name}: copy {copy} of the stack against the reduced 1x CT: RMSE "
              f"{rmse:.3f}/255, max {worst:.0f}/255 over {footprint} px")
        assert footprint > 0.3 * SIZE * SIZE, f"{name}: the picture is (nearly) empty"
        assert worst <= 1.0, f"{name}: the stack's copy differs from the CT by {worst}/255"
        stacked.close()
        one.close()
