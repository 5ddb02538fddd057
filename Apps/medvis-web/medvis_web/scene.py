"""One viewer's VTK scene: a volume rendered by vtkMedVisRaycastMapper into an EGL window.

What it does: reads a DICOM series or a volume file (off the event loop, with progress),
applies presets from our library, windows through the mapper (SetWindowLevel: no table rebuild,
no upload), moves the camera (rotate, pan, zoom), adds one clip plane (keep or cut away),
renders interactive frames (the mapper's level of detail, through the window's desired update
rate) or still ones, and hands back the pixels (numpy) or a PNG.
What it does not: know about the page (session.py) or the mouse (remote_area.py).
Cost: one EGL window and one GL context per scene; the volume's texture lives in the mapper.
The view is framed as medvis-render frames it (front view, head up, ResetCamera), so an offline
medvis-render image of the same window, size and azimuth is the same picture.
"""
import time

import numpy as np

import medvis
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)

BLEND_MODES = ["composite", "mip", "minip", "average", "additive"]
# vtkRenderWindow's desired update rates: interactive frames get 1/15 s (as VTK's interactor),
# still ones as much as they need.
INTERACTIVE_RATE = 15.0
STILL_RATE = 0.0001


class SceneError(RuntimeError):
    """A failure to show in the page (reading, rendering)."""


class _Errors:
    """Collects the error texts a VTK object reports (vtkErrorMacro), shortened."""

    def __init__(self):
        self.texts = []

    @calldata_type(VTK_STRING)
    def __call__(self, obj, event, text):
        text = text or ""
        cut = text.find("): ")
        self.texts.append((text[cut + 3:] if cut >= 0 else text).strip())

    def watch(self, obj):
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def take(self):
        texts, self.texts = self.texts, []
        return "; ".join(t for t in texts if t)


def _guess_modality(image):
    lo, _ = image.GetPointData().GetScalars().GetRange()
    return "CT" if lo <= -500.0 else "MR"


def read_volume(path, kind, progress=None, files=None):
    """Reads a volume (runs in a worker thread: no GL). Returns (vtkImageData, modality, text).

    files: for a DICOM folder, the files the reader may open (Catalog.dicom_files); by default
    the reader lists the folder itself. progress(fraction) is called from that thread. Raises
    SceneError with a clear message.
    """
    errors = _Errors()
    if kind == "dicom":
        reader = medvis.vtkMedVisDICOMSeriesReader()
        if files is None:
            reader.SetDirectoryName(str(path))
        else:
            names = vtkStringArray()
            for name in files:
                names.InsertNextValue(name)
            reader.SetFileNames(names)
        reader.SetCorrectGantryTilt(True)
        reader.SetResampleToUniformSpacing(True)
        errors.watch(reader)
        reader.UpdateInformation()
        if reader.GetNumberOfSeries() == 0 or errors.texts:
            raise SceneError(f"no readable DICOM series in {path.name}"
                             + (f": {errors.take()}" if errors.texts else ""))
    else:
        if not medvis.vtkMedVisVolumeFileReader.CanReadFileName(str(path)):
            raise SceneError(f"{path.name}: not a .vti/.mha/.mhd/.nrrd/.nhdr/.nii/.nii.gz file")
        reader = medvis.vtkMedVisVolumeFileReader()
        reader.SetFileName(str(path))
        errors.watch(reader)
    if progress is not None:
        reader.AddObserver(vtkCommand.ProgressEvent,
                           lambda obj, event: progress(obj.GetProgress()))
    reader.Update()
    image = reader.GetOutputDataObject(0)
    ok = (not errors.texts and image is not None and image.GetPointData().GetScalars() is not None
          and image.GetNumberOfPoints() > 1)
    if not ok:
        why = errors.take()
        if kind == "file" and reader.GetErrorMessage():
            why = reader.GetErrorMessage()
        raise SceneError(f"could not read a volume from {path.name}" + (f": {why}" if why else ""))
    if image.GetNumberOfScalarComponents() != 1:
        raise SceneError(f"{path.name} has {image.GetNumberOfScalarComponents()} components per "
                         "voxel; the web viewer shows single-component volumes")
    modality = _guess_modality(image)
    if kind == "dicom":
        m = reader.GetModality() or ""
        modality = m if m in ("CT", "MR") else modality
    # A copy that does not keep the reader (and its file list) alive.
    out = image.NewInstance()
    out.ShallowCopy(image)
    dims = out.GetDimensions()
    lo, hi = out.GetPointData().GetScalars().GetRange()
    text = (f"{path.name}: {dims[0]}x{dims[1]}x{dims[2]} {out.GetScalarTypeAsString()}, "
            f"{modality}, values {lo:g}..{hi:g}")
    return out, modality, text


class Scene:
    def __init__(self, width=512, height=512):
        self.presets = medvis.vtkMedVisPresetLibrary()
        if not self.presets.LoadBuiltInPresets() or self.presets.GetNumberOfPresets() == 0:
            raise SceneError("cannot load the built-in presets")
        self.errors = _Errors()
        self.mapper = medvis.vtkMedVisRaycastMapper()
        self.errors.watch(self.mapper)
        self.property = vtkVolumeProperty()
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(self.property)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        # The EGL window whether or not DISPLAY is set: the server never needs an X display.
        self.window = medvis.new_render_window(offscreen=True, size=(width, height), egl=True)
        self.window.SetMultiSamples(0)
        self.window.AddRenderer(self.renderer)
        self.window.SetDesiredUpdateRate(STILL_RATE)
        self.errors.watch(self.window)
        self.grab = vtkWindowToImageFilter()
        self.grab.SetInput(self.window)
        self.grab.SetInputBufferTypeToRGB()
        self.grab.ReadFrontBufferOff()
        self.grab.ShouldRerenderOff()
        self.image = None
        self.modality = "CT"
        self.data_range = (0.0, 1.0)
        self.preset = ""
        self.clip_plane = vtkPlane()
        self.clip = {"enabled": False, "axis": "y", "position": 0.5, "mode": "keep"}
        self.interactive = False
        self.last_frame_ms = 0.0
        self.frames = 0

    # ---- data
    def set_image(self, image, modality):
        self.image = image
        self.modality = modality
        lo, hi = image.GetPointData().GetScalars().GetRange()
        self.data_range = (lo, hi if hi > lo else lo + 1.0)
        self.mapper.SetInputData(image)
        if self.image is not None and not self.renderer.GetVolumes().IsItemPresent(self.volume):
            self.renderer.AddVolume(self.volume)
        name = self.presets.GetDefaultPresetName(modality, 0)
        self.apply_preset(name)
        self.reset_camera()
        self.apply_clip()

    def preset_names(self, modality=None):
        names = []
        for i in range(self.presets.GetNumberOfPresets()):
            if modality is None or self.presets.GetPresetModality(i) in (modality, "", "any"):
                names.append(self.presets.GetPresetName(i))
        return names

    def apply_preset(self, name):
        if not name or self.presets.FindPreset(name) < 0:
            raise SceneError(f"unknown preset {name!r}")
        if not self.presets.Apply(name, self.property, self.mapper, 0, 0):
            raise SceneError(f"cannot apply preset {name}")
        self.preset = self.presets.GetPresetName(self.presets.FindPreset(name))

    def set_blend_mode(self, name):
        mode = medvis.vtkMedVisPresetLibrary.BlendModeFromString(name)
        if mode < 0:
            raise SceneError(f"unknown blend mode {name!r}")
        self.mapper.SetBlendMode(mode)

    def blend_mode(self):
        return medvis.vtkMedVisPresetLibrary.BlendModeToString(self.mapper.GetBlendMode())

    # ---- window/level (data units): the mapper's window, no rebuild, no upload
    def window_level(self):
        lo, hi = self.mapper.GetWindow()
        return hi - lo, 0.5 * (lo + hi)

    def set_window_level(self, width, level):
        span = self.data_range[1] - self.data_range[0]
        self.mapper.SetWindowLevel(max(float(width), 1e-3 * span), float(level))

    # ---- camera (world coordinates are DICOM's LPS, as in medvis-render)
    def reset_camera(self):
        camera = self.renderer.GetActiveCamera()
        b = self.volume.GetBounds()
        c = (0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]))
        camera.SetFocalPoint(c)
        camera.SetPosition(c[0], c[1] - 1.0, c[2])
        camera.SetViewUp(0, 0, 1)
        camera.OrthogonalizeViewUp()
        self.renderer.ResetCamera()
        self.renderer.ResetCameraClippingRange()

    def rotate(self, azimuth, elevation):
        camera = self.renderer.GetActiveCamera()
        camera.Azimuth(azimuth)
        camera.Elevation(elevation)
        camera.OrthogonalizeViewUp()
        self.renderer.ResetCameraClippingRange()

    def zoom(self, factor):
        self.renderer.GetActiveCamera().Dolly(factor)
        self.renderer.ResetCameraClippingRange()

    def pan(self, dx, dy):
        """Moves the view by (dx, dy) pixels: the focal plane follows the mouse."""
        camera = self.renderer.GetActiveCamera()
        height = max(self.window.GetSize()[1], 1)
        distance = camera.GetDistance()
        import math
        per_pixel = 2.0 * distance * math.tan(math.radians(camera.GetViewAngle()) / 2.0) / height
        up = np.array(camera.GetViewUp())
        forward = np.array(camera.GetDirectionOfProjection())
        right = np.cross(forward, up)
        shift = (-dx * right - dy * up) * per_pixel
        camera.SetFocalPoint(*(np.array(camera.GetFocalPoint()) + shift))
        camera.SetPosition(*(np.array(camera.GetPosition()) + shift))
        self.renderer.ResetCameraClippingRange()

    # ---- clip plane: through the volume at `position` (0..1 of its extent) along an axis
    def clip_origin_normal(self):
        b = self.volume.GetBounds() if self.image is not None else (0, 1, 0, 1, 0, 1)
        axis = "xyz".index(self.clip["axis"])
        origin = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
        origin[axis] = b[2 * axis] + float(self.clip["position"]) * (b[2 * axis + 1] - b[2 * axis])
        normal = [0.0, 0.0, 0.0]
        normal[axis] = 1.0
        return origin, normal

    def set_clip(self, **changes):
        self.clip.update(changes)
        self.apply_clip()

    def apply_clip(self):
        self.mapper.RemoveAllClippingPlanes()
        if self.clip["enabled"] and self.image is not None:
            origin, normal = self.clip_origin_normal()
            self.clip_plane.SetOrigin(origin)
            self.clip_plane.SetNormal(normal)
            self.mapper.AddClippingPlane(self.clip_plane)
        if self.clip["mode"] == "cut-away":
            self.mapper.SetClippingModeToCutAway()
        else:
            self.mapper.SetClippingModeToKeep()

    # ---- frames
    def resize(self, width, height):
        width, height = max(16, int(width)), max(16, int(height))
        if tuple(self.window.GetSize()) != (width, height):
            self.window.SetSize(width, height)

    def set_interactive(self, interactive):
        self.interactive = bool(interactive)
        self.window.SetDesiredUpdateRate(INTERACTIVE_RATE if interactive else STILL_RATE)

    def render(self):
        started = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()
        self.last_frame_ms = (time.perf_counter() - started) * 1000.0
        self.frames += 1
        why = self.errors.take()
        if why:
            raise SceneError(f"rendering failed: {why}")

    def change_key(self):
        """Changes whenever the next frame would differ (camera, mapper, transfer functions, clip
        plane, size, still or interactive): a frame with the same key need not be drawn again."""
        camera = self.renderer.GetActiveCamera()
        return (camera.GetMTime(), self.mapper.GetMTime(), self.volume.GetMTime(),
                self.clip_plane.GetMTime(), tuple(self.window.GetSize()), self.interactive,
                self.image is not None and self.renderer.GetVolumes().GetNumberOfItems())

    def lod(self):
        """What the last frame used: (sample distance factor, image sample distance)."""
        if self.image is None:
            return 1.0, 1.0
        return self.mapper.GetLastSampleDistanceFactor(), self.mapper.GetLastImageSampleDistance()

    def pixels(self):
        """The last frame, top row first, (rows, cols, 3) uint8."""
        self.grab.Modified()
        self.grab.Update()
        out = self.grab.GetOutput()
        cols, rows, _ = out.GetDimensions()
        rgb = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(rows, cols, -1)
        return np.ascontiguousarray(rgb[::-1, :, :3]), cols, rows

    def png(self):
        """A still, full-quality frame as PNG bytes."""
        was = self.interactive
        self.set_interactive(False)
        self.render()
        self.set_interactive(was)
        self.grab.Modified()
        writer = vtkPNGWriter()
        writer.WriteToMemoryOn()
        writer.SetInputConnection(self.grab.GetOutputPort())
        writer.Write()
        return bytes(memoryview(writer.GetResult()))
