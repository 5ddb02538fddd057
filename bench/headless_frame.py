"""Frame time of the `composite` head scene in whatever window vtkRenderWindow() gives here:
the EGL window with DISPLAY unset, the X window under xvfb-run (bench/headless_frame.sh runs
both). Prints one line per size: window class, size, median and min frame time of N frames
(Render + glFinish, the camera turned 1 degree per frame so that every frame is drawn), and the
median CPU time per frame of the whole process (all llvmpipe threads), which a loaded machine
disturbs less than the wall time.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/headless_frame.py N SIZE...

One process per size is what the shell script does: under Xvfb a second X window in the same
process sometimes aborts ("bad X server connection", PLATFORM.md), the EGL window does not.
"""
import os
import statistics
import sys
import time

from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume, vtkVolumeProperty

import medvis


def main():
    frames = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    sizes = [int(arg) for arg in sys.argv[2:]] or [300, 812]
    phantom = medvis.vtkMedVisHeadPhantomSource()
    phantom.SetDimensions(128, 128, 128)
    phantom.SetSupersampling(2)
    phantom.Update()
    for size in sizes:
        mapper = medvis.vtkMedVisRaycastMapper()
        mapper.SetInputData(phantom.GetOutput())
        prop = vtkVolumeProperty()
        medvis.vtkMedVisHeadPhantomSource.ApplyCTProperty(prop)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        renderer = vtkRenderer()
        renderer.AddVolume(volume)
        # MEDVIS_BENCH_EGL=1: the EGL window even where DISPLAY is set (same process setup as X).
        window = medvis.new_render_window(egl=os.environ.get("MEDVIS_BENCH_EGL") == "1")
        window.SetOffScreenRendering(1)
        window.SetMultiSamples(0)
        window.SetSize(size, size)
        window.AddRenderer(renderer)
        camera = renderer.GetActiveCamera()
        camera.SetPosition(0.0, -1.0, 0.0)
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.Azimuth(-35.0)
        camera.Elevation(20.0)
        renderer.ResetCamera()
        camera.Zoom(1.5)
        window.Render()  # first frame: context, upload, shader compile
        window.WaitForCompletion()
        times = []
        cpu = []  # CPU time of all the process's threads (llvmpipe's too): less load-sensitive
        for _ in range(frames):
            camera.Azimuth(1.0)
            start, start_cpu = time.perf_counter(), time.process_time()
            window.Render()
            window.WaitForCompletion()
            times.append(time.perf_counter() - start)
            cpu.append(time.process_time() - start_cpu)
        assert mapper.GetLastRenderDrew()
        print(f"{window.GetClassName():26s} {size}x{size}: "
              f"median {statistics.median(times)*1e3:7.1f} ms"
              f"  min {min(times)*1e3:7.1f} ms  cpu median {statistics.median(cpu)*1e3:7.1f} ms"
              f"  ({frames} frames)", flush=True)
        window.Finalize()


if __name__ == "__main__":
    main()
