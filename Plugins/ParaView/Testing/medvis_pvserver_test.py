"""A ctest of the ParaView plugin in client-server mode: `mpiexec -np N pvserver` renders one
scene for a pvpython client connected to it, and the client's picture must equal pvbatch's on N
ranks (the same scene script, medvis_pvbatch_scene.py). Run by /usr/bin/python3 inside one Xvfb of
its own (pvserver and pvbatch render through X).

    medvis_pvserver_test.py --ranks 2 --scene composite --outdir DIR

What it shows: the plugin loads on the server's ranks and on the client, the client's proxies
(the source, the representation and its properties) drive the ranks, and the image the server
composites and delivers to the client is the one pvbatch draws (bound: --max, in 8-bit steps;
the default 0: ParaView delivers still renders losslessly). pvserver is stopped however the test
ends.
"""

import argparse
import os
import socket
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from medvis_image_compare import difference, read, volume_pixels  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--pvserver", default="pvserver")
parser.add_argument("--pvpython", default="pvpython")
parser.add_argument("--pvbatch", default="pvbatch")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--ranks", type=int, default=2)
parser.add_argument("--scene", default="composite")
parser.add_argument("--size", type=int, default=300)
parser.add_argument("--max", type=float, default=0.0, help="largest difference, 8-bit steps")
parser.add_argument("--outdir", required=True)
parser.add_argument("--paraview-pythonpath", default="",
                    help="where python3-paraview was unpacked (ParaView's programs only)")
parser.add_argument("--timeout", type=float, default=240.0)
args = parser.parse_args()
os.makedirs(args.outdir, exist_ok=True)

environment = dict(os.environ)
if args.paraview_pythonpath:
    # For ParaView's programs only: this interpreter imports Debian's VTK 9.1.
    environment["PYTHONPATH"] = args.paraview_pythonpath
mpi = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks)]
scene = [os.path.join(here, "medvis_pvbatch_scene.py"), "--scene", args.scene,
         "--size", str(args.size)]
failures = []


def free_port():
    """A TCP port nothing listens on now (pvserver takes it a moment later)."""
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def run(command, out):
    """Runs one ParaView program to completion; returns its output, or fails the test."""
    print("running:", " ".join(command), flush=True)
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=args.timeout, env=environment)
    print(result.stdout, flush=True)
    if result.returncode != 0 or not os.path.exists(out):
        failures.append("%s returned %d without %s" % (command[0], result.returncode, out))
    return result.stdout


# 1. The server: N ranks, waiting for one client on a free port.
port = free_port()
server_command = mpi + [args.pvserver, "--force-offscreen-rendering", "--server-port=%d" % port]
print("running:", " ".join(server_command), flush=True)
server = subprocess.Popen(server_command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, env=environment, start_new_session=True)
server_log = []
ready = threading.Event()


def drain():
    for line in server.stdout:
        server_log.append(line)
        if "Accepting connection" in line:
            ready.set()
    ready.set()  # ended: stop waiting


threading.Thread(target=drain, daemon=True).start()
client_png = os.path.join(args.outdir, "pvserver-%s-%dranks.png" % (args.scene, args.ranks))
batch_png = os.path.join(args.outdir, "pvserver-%s-%dranks-pvbatch.png" % (args.scene, args.ranks))
for path in (client_png, batch_png):
    if os.path.exists(path):
        os.remove(path)
try:
    if not ready.wait(args.timeout) or server.poll() is not None:
        failures.append("pvserver did not start accepting connections")
    else:
        # 2. The client: pvpython draws the scene on the server and saves what it receives.
        log = run([args.pvpython, "--force-offscreen-rendering"] + scene +
                  ["--connect", "localhost:%d" % port, "--out", client_png], client_png)
        if "ranks %d" % args.ranks not in log:
            failures.append("the client did not see %d server ranks" % args.ranks)
        # pvserver ends when its only client disconnects.
        try:
            server.wait(timeout=60)
        except subprocess.TimeoutExpired:
            failures.append("pvserver did not exit after the client disconnected")
finally:
    if server.poll() is None:
        os.killpg(server.pid, 9)
        server.wait()
    time.sleep(0.1)
    print("pvserver output:\n" + "".join(server_log), flush=True)
if "ERROR" in "".join(server_log):
    failures.append("pvserver reported an error")

# 3. The same scene in pvbatch on as many ranks.
if not failures:
    run(mpi + [args.pvbatch, "--force-offscreen-rendering"] + scene + ["--out", batch_png],
        batch_png)
if not failures:
    client, batch = read(client_png), read(batch_png)
    shown = volume_pixels(batch)
    print("pvbatch: %d of %d pixels show the scene" % (shown, batch.shape[0] * batch.shape[1]))
    if shown < 0.05 * batch.shape[0] * batch.shape[1]:
        failures.append("the pvbatch image shows almost nothing")
    if client.shape != batch.shape:
        failures.append("image sizes differ: %s and %s" % (client.shape, batch.shape))
    else:
        largest, mean, over = difference(client, batch, args.max)
        print("pvserver + pvpython (%d ranks) against pvbatch (%d ranks), %s: max %.0f/255, "
              "mean %.4f/255, %d pixels beyond %g" % (args.ranks, args.ranks, args.scene,
                                                      largest, mean, over, args.max))
        if largest > args.max:
            failures.append("max difference %.0f/255 > %g/255" % (largest, args.max))

for failure in failures:
    print("FAILED:", failure)
print("medvis-pvserver-test: %s" % ("failed" if failures else "passed"))
sys.exit(1 if failures else 0)
