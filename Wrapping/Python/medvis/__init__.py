"""MedVis VolumeRaycast for Python.

    from medvis import vtkMedVisRaycastMapper, vtkMedVisHeadPhantomSource
    from medvis import vtkMedVisDICOMSeriesReader
    from medvis import vtkMedVisPresetLibrary
    from medvis import vtkMedVisVolumeFileReader

The classes are VTK objects: they plug into pipelines built with Debian's `vtk` package.

Headless (docs/HEADLESS.md): with DISPLAY unset or empty `vtkRenderWindow()` is an EGL window
(no X server), with DISPLAY set the usual X window. On Debian's VTK 9.1 (X only) importing this
package registers vtkMedVisHeadlessFactory, which hands out our vtkMedVisEGLRenderWindow; on VTK
9.4+ (pip's `vtk`) VTK falls back to its own vtkEGLRenderWindow and that module is not built.
`new_render_window()` makes one either way.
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
from vtkmodules.vtkCommonCore import vtkVersion as _vtkVersion

# VTK 9.4+ has an EGL window of its own: MedVis::RenderingEGL is built for older VTKs only (the
# same rule as its vtk.module CONDITION), so a 9.1 build that lacks it fails here, loudly.
_VTK_HAS_EGL_WINDOW = (_vtkVersion.GetVTKMajorVersion(), _vtkVersion.GetVTKMinorVersion()) >= (9, 4)
if not _VTK_HAS_EGL_WINDOW:
    # Loading this module registers the headless factory (a static initializer of the library).
    from .vtkMedVisRenderingEGL import *  # noqa: F401,F403



def is_headless():
    """True when there is no X display (DISPLAY unset or empty): render windows are EGL ones."""
    if _VTK_HAS_EGL_WINDOW:
        import os

        return not os.environ.get("DISPLAY")
    return vtkMedVisHeadlessFactory.IsHeadless()


def _new_vtk_egl_window():
    """VTK 9.4+'s own vtkEGLRenderWindow, made through VTK's window factory.

    Not `vtkEGLRenderWindow()`: VTK 9.4+ reaches libEGL through glad, and only the factory
    (vtkOpenGLRenderWindow::New) loads glad's core EGL entry points first. A vtkEGLRenderWindow
    constructed directly, as the first EGL window of a process, calls glad's still-null
    eglQueryString in its first Render() (vtkEGLRenderWindow::SetDeviceAsDisplay) and the process
    dies with SIGSEGV (VTK 9.5.0, seen in medvis-web's session: docs/TESTING.md). The factory picks
    the window by VTK_DEFAULT_OPENGL_WINDOW, which is set for this one call and restored. It also
    opens and closes one EGL context to check that EGL works (a few ms).
    """
    import os

    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    key = "VTK_DEFAULT_OPENGL_WINDOW"
    previous = os.environ.get(key)
    os.environ[key] = "vtkEGLRenderWindow"
    try:
        window = vtkRenderWindow()
    finally:
        if previous is None:
            del os.environ[key]
        else:
            os.environ[key] = previous
    # Without a working EGL the factory warns and hands out another window (OSMesa): refuse it.
    if window is None or not window.IsA("vtkEGLRenderWindow"):
        got = window.GetClassName() if window is not None else "none"
        raise RuntimeError("VTK could not make an EGL render window (libEGL missing or no EGL "
                           f"device; it offered {got}); see VTK's warning above")
    return window


def new_render_window(offscreen=None, size=None, egl=None):
    """A render window that works here: EGL without an X display, the X window with one.

    offscreen: None leaves the choice to the window (an EGL window is always offscreen; an X
        window is shown), True renders offscreen, False asks for a visible window (ignored by
        EGL windows, which cannot be shown).
    size: optional (width, height).
    egl: True gives an EGL window even where DISPLAY is set (offscreen renders on a desktop
        without touching X): vtkMedVisEGLRenderWindow on VTK 9.1, VTK's vtkEGLRenderWindow on
        9.4+; otherwise vtkRenderWindow() decides by DISPLAY.
    """
    # Imported here so that the module stays cheap to import.
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    if egl and _VTK_HAS_EGL_WINDOW:
        window = _new_vtk_egl_window()
    elif egl:
        window = vtkMedVisEGLRenderWindow()
    else:
        window = vtkRenderWindow()
    if window is None:
        raise RuntimeError("VTK has no render window class registered (vtkRenderingOpenGL2?)")
    if offscreen is not None:
        window.SetOffScreenRendering(1 if offscreen else 0)
    if size is not None:
        window.SetSize(int(size[0]), int(size[1]))
    return window


__all__ = [name for name in dir() if name.startswith("vtkMedVis")] + [
    "is_headless", "new_render_window"]
