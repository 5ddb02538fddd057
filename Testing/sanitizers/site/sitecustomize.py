"""Loaded first by Testing/sanitizers/python3 (the interpreter of the sanitizer build's tests).

The interpreter runs with leak checking off (see that script); the programs it starts get the
caller's ASAN_OPTIONS and LD_PRELOAD back, and Python children started as sys.executable come
through the wrapper again (LD_PRELOAD of the runtimes, leak checking off for them too).
"""
import os
import sys

_child = os.environ.pop("MEDVIS_SANITIZER_CHILD_ASAN_OPTIONS", None)
if _child is not None:
    os.environ["ASAN_OPTIONS"] = _child
    sys.executable = os.environ.get("MEDVIS_SANITIZER_PYTHON", sys.executable)
# Children do not inherit the preloaded runtimes: our instrumented programs load them anyway, and
# programs that are not ours (Xvfb, cmake) must not run under ASan's leak check.
_preload = os.environ.pop("MEDVIS_SANITIZER_CHILD_LD_PRELOAD", None)
if _preload is not None:
    if _preload:
        os.environ["LD_PRELOAD"] = _preload
    else:
        os.environ.pop("LD_PRELOAD", None)

# Debian's own sitecustomize (the apport hook), which this file shadows.
try:
    import apport_python_hook
except ImportError:
    pass
else:
    apport_python_hook.install()
