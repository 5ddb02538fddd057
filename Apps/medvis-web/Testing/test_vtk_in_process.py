"""The VTK that medvis-web's processes load (run by MedVis.Web.Browser, no browser).

The web venv (scripts/install-web-deps.sh) sees Debian's VTK 9.1 through its system site
packages, and the VTK 9.5 leg puts the wheel's `vtkmodules` first on PYTHONPATH instead. A
launcher and its sessions inherit this process's interpreter and environment, so what this
process loads is what they load: the VTK the build was made with (MEDVIS_WEB_VTK_VERSION, from
CMake), and every libvtk* from one folder, so no mix of two VTKs in one process. And the
window a session renders into (scene.py: medvis.new_render_window(egl=True)) renders as the
first window of a process: on VTK 9.5 a directly made vtkEGLRenderWindow did not (SIGSEGV in its
first Render(), docs/TESTING.md); here that fails in a second, not after the page timeouts.
"""
import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _mapped_vtk_libraries():
    folders = {}
    with open("/proc/self/maps") as maps:
        for line in maps:
            path = line.split()[-1] if len(line.split()) >= 6 else ""
            name = os.path.basename(path)
            # VTK's own libraries (libvtkCommonCore*.so...), not ours (libvtkMedVis*).
            if name.startswith("libvtk") and not name.startswith("libvtkMedVis"):
                folders.setdefault(os.path.dirname(os.path.realpath(path)), set()).add(name)
    return folders


def test_one_vtk_the_build_was_made_with():
    expected = os.environ.get("MEDVIS_WEB_VTK_VERSION")
    if not expected:
        pytest.fail("MEDVIS_WEB_VTK_VERSION is not set (ctest sets it to the build's VTK version)")
    # What scene.py imports and the window it makes. This pytest process renders nothing else
    # (launchers, sessions and medvis-render are child processes), so this is its first window.
    import medvis
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray, vtkVersion
    from vtkmodules.vtkRenderingCore import vtkRenderer

    window = medvis.new_render_window(offscreen=True, size=(16, 16), egl=True)
    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 0.0, 0.0)
    window.AddRenderer(renderer)
    window.Render()
    pixel = vtkUnsignedCharArray()
    window.GetPixelData(8, 8, 8, 8, 0, pixel, 0)
    assert pixel.GetTuple3(0) == (255.0, 0.0, 0.0), (window.GetClassName(), pixel.GetTuple3(0))
    window.Finalize()

    assert vtkVersion.GetVTKVersion() == expected, (vtkVersion.GetVTKVersion(), expected)
    folders = _mapped_vtk_libraries()
    assert len(folders) == 1, f"libvtk* loaded from more than one folder: {folders}"
