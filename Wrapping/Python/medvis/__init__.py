"""MedVis VolumeRaycast for Python.

    from medvis import vtkMedVisRaycastMapper, vtkMedVisHeadPhantomSource
    from medvis import vtkMedVisDICOMSeriesReader
    from medvis import vtkMedVisPresetLibrary
    from medvis import vtkMedVisVolumeFileReader

The classes are VTK objects: they plug into pipelines built with Debian's `vtk` package.

Headless: importing this package registers vtkMedVisHeadlessFactory, so that with DISPLAY unset
or empty `vtkRenderWindow()` is a vtkMedVisEGLRenderWindow (EGL, no X server) and with DISPLAY
set the usual X window (docs/HEADLESS.md). `new_render_window()` makes one either way.
"""
# The wrapped base classes (vtkVolumeMapper, vtkImageAlgorithm, ...) must be loaded first.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolume  # noqa: F401

from .vtkMedVisVolumeRaycast import *  # noqa: F401,F403
from .vtkMedVisDICOMSeries import *  # noqa: F401,F403
from .vtkMedVisPresets import *  # noqa: F401,F403
from .vtkMedVisVolumeIO import *  # noqa: F401,F403
# Loading this module registers the headless factory (a static initializer of the library).
from .vtkMedVisRenderingEGL import *  # noqa: F401,F403



def is_headless():
    """True when there is no X display (DISPLAY unset or empty): render windows are EGL ones."""
    return vtkMedVisHeadlessFactory.IsHeadless()


def new_render_window(offscreen=None, size=None, egl=None):
    """A render window that works here: EGL without an X display, the X window with one.

    offscreen: None leaves the choice to the window (an EGL window is always offscreen; an X
        window is shown), True renders offscreen, False asks for a visible window (ignored by
        EGL windows, which cannot be shown).
    size: optional (width, height).
    egl: True gives a vtkMedVisEGLRenderWindow even where DISPLAY is set (offscreen renders on a
        desktop without touching X); otherwise vtkRenderWindow() decides by DISPLAY.
    """
    # Imported here so that the module stays cheap to import.
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    window = vtkMedVisEGLRenderWindow() if egl else vtkRenderWindow()
    if window is None:
        raise RuntimeError("VTK has no render window class registered (vtkRenderingOpenGL2?)")
    if offscreen is not None:
        window.SetOffScreenRendering(1 if offscreen else 0)
    if size is not None:
        window.SetSize(int(size[0]), int(size[1]))
    return window


__all__ = [name for name in dir() if name.startswith("vtkMedVis")] + [
    "is_headless", "new_render_window"]
