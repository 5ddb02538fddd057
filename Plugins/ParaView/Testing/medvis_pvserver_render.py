"""A ctest fixture of the ParaView plugin in client-server mode: one `mpiexec -np N pvserver`
session renders every scene the client-server tests need, for one pvpython client connected to
it (medvis_pvbatch_scene.py --connect --scenes ... --client-checks), into --outdir, and keeps
what the client printed in OUTDIR/render-<N>ranks.log and what the server printed in
OUTDIR/pvserver-<N>ranks.log (run by /usr/bin/python3 inside one Xvfb of its own: pvserver
renders through X).

    medvis_pvserver_render.py --ranks 2 --outdir DIR --scenes phantom/composite/200/pieces ...

Why one server session for many scenes: each pvserver start (MPI, the plugin, an X window per
rank, the connection) costs seconds, like a pvbatch start. What is asserted lives in the
comparison tests (medvis_pvbatch_test.py --rendered --server-dir, FIXTURES_REQUIRED): each one
holds the client's picture of its scene to pvbatch's on as many ranks, what the server's ranks
drew to 1 rank, and the client's other renders (--client-checks) to the scene's picture. This
run fails only when the server or the client does (no connection, a non-zero exit, no summary
line, a hang past --timeout, an error in the server's output): then the comparisons are not
run, which ctest counts as failed. Everything a previous run left for these scenes is deleted
first. pvserver is stopped however the run ends.
"""

import argparse
import os
import re
import socket
import subprocess
import sys
import threading
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from medvis_paraview_env import paraview_environment  # noqa: E402
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--pvserver", default="pvserver")
parser.add_argument("--pvpython", default="pvpython")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--ranks", type=int, default=2)
parser.add_argument("--scenes", nargs="+", required=True, metavar="SOURCE/SCENE/SIZE[/pieces]")
parser.add_argument("--outdir", required=True)
parser.add_argument("--ct-file", help="the real CT as .vti, for the ct scenes (medvis_ct_to_vti.py)")
parser.add_argument("--paraview-pythonpath", default="",
                    help="where python3-paraview was unpacked (ParaView's programs only)")
parser.add_argument("--timeout", type=float, default=400.0)
args = parser.parse_args()
os.makedirs(args.outdir, exist_ok=True)

environment = paraview_environment(args.paraview_pythonpath)
failures = []

client_log_path = os.path.join(args.outdir, "render-%dranks.log" % args.ranks)
server_log_path = os.path.join(args.outdir, "pvserver-%dranks.log" % args.ranks)
stale = [client_log_path, server_log_path]
for spec in args.scenes:
    source, scene = spec.split("/")[:2]
    base = os.path.join(args.outdir, "%s-%s-%dranks" % (source, scene, args.ranks))
    stale += [base + ".png", base + "-again.png", base + "-resized.png"]
    stale += ["%s-piece-rank%d.%s" % (base, r, e) for r in range(args.ranks)
              for e in ("png", "txt", "depth", "piece")]
for old in stale:
    if os.path.exists(old):
        os.remove(old)


def free_port():
    """A TCP port nothing listens on now (pvserver takes it a moment later)."""
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def write_whole(path, text):
    """Written whole, then renamed: a comparison never reads half a log."""
    with open(path + ".part", "w") as f:
        f.write(text)
    os.replace(path + ".part", path)


# 1. The server: N ranks, waiting for one client on a free port.
port = free_port()
server_command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks),
                  args.pvserver, "--force-offscreen-rendering", "--server-port=%d" % port]
print("running:", " ".join(server_command), flush=True)
started = time.time()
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
client_output = ""
try:
    if not ready.wait(args.timeout) or server.poll() is not None:
        failures.append("pvserver did not start accepting connections")
    else:
        # 2. The client: pvpython draws the scenes on the server and saves what it receives.
        client_command = [args.pvpython, "--force-offscreen-rendering",
                          os.path.join(here, "medvis_pvbatch_scene.py"),
                          "--connect", "localhost:%d" % port, "--client-checks",
                          "--outdir", args.outdir, "--scenes"] + args.scenes
        if args.ct_file:
            client_command += ["--ct-file", args.ct_file]
        print("running:", " ".join(client_command), flush=True)
        try:
            result = subprocess.run(client_command, stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True, timeout=args.timeout,
                                    env=environment)
            client_output = result.stdout
            if result.returncode != 0:
                failures.append("the client returned %d" % result.returncode)
        except subprocess.TimeoutExpired as expired:
            client_output = expired.stdout or ""
            if isinstance(client_output, bytes):
                client_output = client_output.decode(errors="replace")
            failures.append("the client ran past %.0f s (a server rank waiting for the others?)"
                            % args.timeout)
        summary = re.search(r"medvis-pvbatch: (\d+) scenes drawn", client_output)
        if not summary or int(summary.group(1)) != len(args.scenes):
            failures.append("the client did not get through its %d scenes" % len(args.scenes))
        if "ranks %d," % args.ranks not in client_output:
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
write_whole(client_log_path, client_output)
write_whole(server_log_path, "".join(server_log))
print(client_output, flush=True)
print("pvserver output:\n" + "".join(server_log), flush=True)
print("pvserver on %d ranks and a pvpython client, %d scenes: %.1f s"
      % (args.ranks, len(args.scenes), time.time() - started))
if "ERROR" in "".join(server_log):
    failures.append("pvserver reported an error")

for failure in failures:
    print("FAILED:", failure)
print("medvis-pvserver-render: %s" % ("failed" if failures else "passed"))
sys.exit(1 if failures else 0)
