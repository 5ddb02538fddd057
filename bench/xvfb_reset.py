"""Probe of the Xvfb abort (docs/HEADLESS.md, "Why VTK's X window aborted under xvfb-run").

    xvfb_reset.py xopen N     N back-to-back XOpenDisplay()/XCloseDisplay() pairs (libX11 only, no VTK,
                              no GL); prints how many XOpenDisplay() calls failed
    xvfb_reset.py vtk N       N VTK 9.1 render windows one after another, each rendered and finalized
                              (what a test process does); prints how many were made before an abort
Run inside an X server (bench/xvfb_reset.sh starts the servers to compare).
"""
import ctypes
import sys


def xopen(n):
    x11 = ctypes.CDLL("libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
    failed = 0
    for _ in range(n):
        display = x11.XOpenDisplay(None)
        if not display:
            failed += 1
            continue
        x11.XSync(display, 0)
        x11.XCloseDisplay(display)  # 0 clients left: a server without -noreset resets now
    print(f"xopen {n} {failed}")


def vtk_windows(n):
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the X window)
    for i in range(n):
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(64, 64)
        window.AddRenderer(vtkRenderer())
        window.Render()
        window.Finalize()
        print(f"window {i + 1}", flush=True)
    print(f"vtk {n} 0")


if __name__ == "__main__":
    {"xopen": xopen, "vtk": vtk_windows}[sys.argv[1]](int(sys.argv[2]))
