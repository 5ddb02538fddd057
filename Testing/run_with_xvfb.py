#!/usr/bin/env python3
"""Runs one command inside an X server of its own: a private Xvfb, started for this command only.

    run_with_xvfb.py [--screen WxHxD] [--timeout S] -- COMMAND [ARGS...]

Only the tests that truly need X use it (the Qt viewer, and the few scenes that prove the X and EGL
windows give identical pictures); everything else renders through the EGL window with DISPLAY unset.
Why not `xvfb-run -a` (docs/HEADLESS.md, "Why Xvfb aborted VTK"):

- `-noreset`: without it Xvfb resets itself whenever its last client disconnects, and a connection
  that arrives during the reset is closed by the server. VTK 9.1's X window opens a display
  connection per window and closes it in Finalize(), so the next window's XOpenDisplay() can fail
  and vtkXOpenGLRenderWindow aborts ("bad X server connection"). Measured here: 85-96 of 300
  back-to-back XOpenDisplay() calls failed under `xvfb-run -a`, 0 of 600 with -noreset.
- `-displayfd`: the server itself picks a free display number and writes it to a pipe, atomically.
  `xvfb-run -a` guesses a number from /tmp/.X*-lock files, which two tests starting at the same
  moment (ctest -j, or another job on the machine) can both pick.
- `-nolisten tcp`, a fresh auth cookie in a private folder: nothing outside this command can use or
  disturb the server.

The command's exit status is passed on (a signal as 128 + signal number, as a shell does); the
server is stopped however the command ends, and dies with this script even if it is killed
(PR_SET_PDEATHSIG). Exit status 1 with a message when Xvfb is missing or does not start.
"""
import argparse
import ctypes
import os
import secrets
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time

PR_SET_PDEATHSIG = 1


def fail(message):
    print(f"run_with_xvfb: error: {message}", file=sys.stderr, flush=True)
    sys.exit(1)


def die_with_parent():
    """Runs in the child before exec: SIGTERM when this script dies, even by SIGKILL (a ctest timeout)."""
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def write_cookie(xauth, path, display, cookie):
    """An MIT-MAGIC-COOKIE-1 entry for `display` in the auth file `path`."""
    subprocess.run([xauth, "-q", "-f", path, "add", display, "MIT-MAGIC-COOKIE-1", cookie],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)


def start_server(xvfb, screen, auth, log, timeout):
    """Starts Xvfb; returns (process, display) once it accepts connections."""
    read_fd, write_fd = os.pipe()
    command = [xvfb, "-displayfd", str(write_fd), "-noreset", "-nolisten", "tcp", "-auth", auth,
               "-screen", "0", screen]
    server = subprocess.Popen(command, pass_fds=(write_fd,), stdout=log, stderr=log,
                              stdin=subprocess.DEVNULL, preexec_fn=die_with_parent)
    os.close(write_fd)
    # Xvfb writes the display number followed by a newline once it is ready for clients.
    number, deadline = b"", time.monotonic() + timeout
    while not number.endswith(b"\n"):
        left = deadline - time.monotonic()
        if left <= 0 or server.poll() is not None:
            break
        ready, _, _ = select.select([read_fd], [], [], min(left, 0.5))
        if ready:
            chunk = os.read(read_fd, 16)
            if not chunk:
                break
            number += chunk
    os.close(read_fd)
    if not number.strip().isdigit():
        stop_server(server)
        log.seek(0)
        fail(f"Xvfb did not start within {timeout:g} s; its log:\n{log.read().decode(errors='replace')}")
    return server, ":" + number.strip().decode()


def stop_server(server):
    if server.poll() is None:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--screen", default="1280x1024x24", help="WxHxD of screen 0")
    parser.add_argument("--timeout", type=float, default=30, help="seconds Xvfb may take to start")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        fail("no command given (run_with_xvfb.py [--screen WxHxD] -- COMMAND ...)")
    xvfb, xauth = shutil.which("Xvfb"), shutil.which("xauth")
    if not xvfb or not xauth:
        fail("Xvfb and xauth are needed (Debian packages xvfb and xauth; scripts/install-deps.sh)")

    with tempfile.TemporaryDirectory(prefix="medvis-xvfb-") as folder:
        # The server accepts the cookie of any entry in its -auth file; the client needs one for
        # the display number the server picked, which is known only once it runs.
        cookie = secrets.token_hex(16)
        server_auth, client_auth = os.path.join(folder, "server"), os.path.join(folder, "client")
        write_cookie(xauth, server_auth, ":0", cookie)
        with open(os.path.join(folder, "xvfb.log"), "w+b") as log:
            server, display = start_server(xvfb, args.screen, server_auth, log, args.timeout)
            try:
                write_cookie(xauth, client_auth, display, cookie)
                env = dict(os.environ, DISPLAY=display, XAUTHORITY=client_auth)
                print(f"run_with_xvfb: private Xvfb on {display} ({args.screen}, -noreset)", flush=True)
                child = subprocess.Popen(command, env=env, preexec_fn=die_with_parent)
                # ctest stops a test that runs too long with SIGTERM (then SIGKILL): pass it on.
                for sig in (signal.SIGTERM, signal.SIGINT):
                    signal.signal(sig, lambda number, frame: child.send_signal(number))
                code = child.wait()
            finally:
                stop_server(server)
    sys.exit(128 - code if code < 0 else code)


if __name__ == "__main__":
    main()
