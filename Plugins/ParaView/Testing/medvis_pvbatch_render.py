"""A ctest fixture of the ParaView plugin: one pvbatch run on N ranks (mpiexec) draws every scene
that the comparison tests need from N ranks (medvis_pvbatch_scene.py --scenes), into --outdir,
and keeps what it printed in OUTDIR/render-<N>ranks.log (run by /usr/bin/python3 inside one Xvfb
of its own per run).

    medvis_pvbatch_render.py --ranks 2 --outdir DIR --scenes phantom/composite/200/pieces ...

Why one run for many scenes: a pvbatch start (MPI, paraview.simple, the plugin, an X window)
costs about as much as drawing a scene, and the 1-rank references were drawn again by every
test that needed them. What is asserted lives in the comparison tests
(medvis_pvbatch_test.py --rendered, FIXTURES_REQUIRED): each one reads its own scene's PNGs and
its own part of the log, and fails when either is missing. This run fails only when pvbatch does
(a crash, a non-zero exit, no summary line): then every comparison that needs it is not run, which
ctest counts as failed. Everything a previous run left for these scenes is deleted first, so that
no comparison can read a stale picture.
"""

import argparse
import os
import re
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from medvis_paraview_env import paraview_environment  # noqa: E402
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--pvbatch", default="pvbatch")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--ranks", type=int, required=True)
parser.add_argument("--scenes", nargs="+", required=True, metavar="SOURCE/SCENE/SIZE[/pieces]")
parser.add_argument("--outdir", required=True)
parser.add_argument("--paraview-pythonpath", default="",
                    help="where python3-paraview was unpacked (pvbatch's PYTHONPATH only)")
parser.add_argument("--ct-file", help="the real CT as .vti, for the ct scenes (medvis_ct_to_vti.py)")
parser.add_argument("--dicom-dir", help="the real CT's DICOM series, for the dicom scenes")
parser.add_argument("--timeout", type=float, default=600.0)
args = parser.parse_args()
os.makedirs(args.outdir, exist_ok=True)

log_path = os.path.join(args.outdir, "render-%dranks.log" % args.ranks)
stale = [log_path]
for spec in args.scenes:
    source, scene = spec.split("/")[:2]
    base = os.path.join(args.outdir, "%s-%s-%dranks" % (source, scene, args.ranks))
    stale.append(base + ".png")
    stale += ["%s-piece-rank%d.%s" % (base, r, e) for r in range(args.ranks)
              for e in ("png", "txt", "depth", "piece")]
for old in stale:
    if os.path.exists(old):
        os.remove(old)

command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks),
           args.pvbatch, "--force-offscreen-rendering",
           os.path.join(here, "medvis_pvbatch_scene.py"), "--outdir", args.outdir,
           "--scenes"] + args.scenes
if args.ct_file:
    command += ["--ct-file", args.ct_file]
if args.dicom_dir:
    command += ["--dicom-dir", args.dicom_dir]
print("running:", " ".join(command), flush=True)
environment = paraview_environment(args.paraview_pythonpath)
started = time.time()
try:
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=args.timeout, env=environment)
    output, returncode = result.stdout, result.returncode
except subprocess.TimeoutExpired as expired:
    output = expired.stdout or ""
    if isinstance(output, bytes):
        output = output.decode(errors="replace")
    returncode = None
elapsed = time.time() - started
# Written whole, then renamed: a comparison never reads half a log.
with open(log_path + ".part", "w") as log:
    log.write(output)
os.replace(log_path + ".part", log_path)
print(output, flush=True)
print("pvbatch on %d ranks, %d scenes: %.1f s" % (args.ranks, len(args.scenes), elapsed))

summary = re.search(r"medvis-pvbatch: (\d+) scenes drawn", output)
failure = None
if returncode is None:
    failure = "pvbatch on %d ranks ran past %.0f s" % (args.ranks, args.timeout)
elif returncode != 0:
    failure = "pvbatch on %d ranks returned %d" % (args.ranks, returncode)
elif not summary or int(summary.group(1)) != len(args.scenes):
    failure = "pvbatch on %d ranks did not get through its %d scenes" % (args.ranks,
                                                                         len(args.scenes))
if failure:
    print("FAILED:", failure)
print("medvis-pvbatch-render: %s" % ("failed" if failure else "passed"))
sys.exit(1 if failure else 0)
