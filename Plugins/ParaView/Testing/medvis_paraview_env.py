"""The environment of ParaView's own programs (pvbatch, pvserver, pvpython, paraview) in the
plugin's tests, one definition for every launcher.

- PYTHONPATH: ParaView's Python packages (python3-paraview unpacked privately), for ParaView's
  programs only: the test's own interpreter imports Debian's VTK 9.1, they ParaView's VTK.
- In the sanitizer build (`scripts/test.sh --sanitize`, which exports MEDVIS_SANITIZER_PRELOAD)
  our plugin is instrumented and ParaView's programs are not: they get the sanitizer runtimes
  preloaded (without them the plugin cannot load: "ASan runtime does not come first in initial
  library list"), and leak checking off, as Testing/sanitizers/python3 does for the interpreter:
  the exit-time leaks of ParaView, MPI and Python are not ours to find; memory errors in our code
  still are.

As a program: `medvis_paraview_env.py [--paraview-pythonpath P] -- command ...` runs the command
in that environment (the ctest of the example script) and exits with its status.
"""
import os
import subprocess
import sys


def paraview_environment(paraview_pythonpath=None):
    environment = dict(os.environ)
    if paraview_pythonpath:
        environment["PYTHONPATH"] = paraview_pythonpath
    preload = os.environ.get("MEDVIS_SANITIZER_PRELOAD")
    if preload:
        environment["LD_PRELOAD"] = " ".join(
            part for part in (preload, environment.get("LD_PRELOAD")) if part)
        environment["ASAN_OPTIONS"] = ":".join(
            part for part in (environment.get("ASAN_OPTIONS"), "detect_leaks=0") if part)
    return environment


if __name__ == "__main__":
    arguments = sys.argv[1:]
    pythonpath = None
    if arguments[:1] == ["--paraview-pythonpath"]:
        pythonpath, arguments = arguments[1], arguments[2:]
    if arguments[:1] == ["--"]:
        arguments = arguments[1:]
    if not arguments:
        sys.exit("usage: medvis_paraview_env.py [--paraview-pythonpath P] -- command ...")
    sys.exit(subprocess.call(arguments, env=paraview_environment(pythonpath)))
