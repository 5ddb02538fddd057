"""Runs a program that is not instrumented but loads our instrumented code, in the sanitizer
build (scripts/test.sh --sanitize exports MEDVIS_SANITIZER_PRELOAD): the sanitizer runtimes
preloaded (without them our code cannot load: "ASan runtime does not come first in initial
library list") and leak checking off for it, as Testing/sanitizers/python3 does for
/usr/bin/python3: the exit-time leaks of that program are not ours to find; memory errors in our
code still are. Outside the sanitizer build the command runs unchanged. Used by MedVis.Web.Browser
(the web venv's Python imports medvis in the test process, its launcher and its sessions).

    python3 Testing/sanitizers/host.py -- command ...
"""
import os
import subprocess
import sys

arguments = sys.argv[1:]
if arguments[:1] == ["--"]:
    arguments = arguments[1:]
if not arguments:
    sys.exit("usage: host.py -- command ...")
environment = dict(os.environ)
preload = environment.get("MEDVIS_SANITIZER_PRELOAD")
if preload:
    environment["LD_PRELOAD"] = " ".join(p for p in (preload, environment.get("LD_PRELOAD")) if p)
    environment["ASAN_OPTIONS"] = ":".join(
        p for p in (environment.get("ASAN_OPTIONS"), "detect_leaks=0") if p)
    # The programs that are not ours and that the command starts without our code (the browser)
    # take this back (Apps/medvis-web/Testing: the chromium driver's environment).
    environment["MEDVIS_SANITIZER_HOST_CHILD_LD_PRELOAD"] = os.environ.get("LD_PRELOAD", "")
sys.exit(subprocess.call(arguments, env=environment))
