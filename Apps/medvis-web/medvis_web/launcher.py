"""medvis-web's front door: one small HTTP server that gives every page its own session.

What it does: `medvis-web --data DIR --port N` listens on N; each GET / starts a session
process (session.py: a trame server with its own Scene on a free port of the same host),
waits for it to say it is ready and redirects the browser there. Sessions end on their own
when their page has been closed for --idle-timeout seconds; all of them end with the launcher
(SIGTERM, SIGINT, or its failure).
What it does not: render, read data or proxy the sessions' traffic (the browser talks to its
session directly; a deployment behind one port would put a reverse proxy in front).
Cost: one process per open page (a few hundred MB with a CT loaded); --max-sessions bounds it.
"""
import argparse
import asyncio
import html
import os
import signal
import sys
from pathlib import Path

from aiohttp import web

from .session import READY_LINE

HERE = Path(__file__).resolve().parent


def die_with_parent():
    """In the child, before exec: SIGTERM when the launcher dies, even by SIGKILL (Linux)."""
    try:
        import ctypes
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


class Launcher:
    def __init__(self, args):
        self.args = args
        self.sessions = []  # asyncio subprocesses
        self.lock = asyncio.Lock()

    def alive(self):
        self.sessions = [p for p in self.sessions if p.returncode is None]
        return self.sessions

    async def start_session(self):
        env = dict(os.environ)
        env.pop("DISPLAY", None)  # the sessions render through EGL, never through X
        env["PYTHONPATH"] = os.pathsep.join(
            [str(HERE.parent)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
        proc = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "medvis_web.session", "--data", self.args.data,
            "--host", self.args.host, "--port", "0", "--server",
            "--timeout", str(self.args.idle_timeout),
            stdout=asyncio.subprocess.PIPE, stderr=None, env=env, start_new_session=True,
            preexec_fn=die_with_parent)
        self.sessions.append(proc)
        try:
            port = await asyncio.wait_for(self._ready_port(proc), self.args.start_timeout)
        except (asyncio.TimeoutError, RuntimeError):
            self._terminate(proc)
            raise
        asyncio.ensure_future(self._drain(proc))
        return port

    async def _ready_port(self, proc):
        while True:
            line = await proc.stdout.readline()
            if not line:
                raise RuntimeError("the session process ended before it was ready")
            text = line.decode(errors="replace").strip()
            if text.startswith(READY_LINE):
                return int(text[len(READY_LINE):])
            print(f"[session {proc.pid}] {text}", flush=True)

    async def _drain(self, proc):
        while True:
            line = await proc.stdout.readline()
            if not line:
                break
            print(f"[session {proc.pid}] {line.decode(errors='replace').rstrip()}", flush=True)
        await proc.wait()

    def _terminate(self, proc):
        if proc.returncode is None:
            try:
                os.killpg(proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass

    async def stop_all(self):
        procs = self.alive()
        for proc in procs:
            self._terminate(proc)
        for proc in procs:
            try:
                await asyncio.wait_for(proc.wait(), 5)
            except asyncio.TimeoutError:
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass

    # ---- HTTP
    async def index(self, request):
        async with self.lock:
            if len(self.alive()) >= self.args.max_sessions:
                return self.page(503, "Too many sessions",
                                 f"{self.args.max_sessions} viewer sessions are open; close one "
                                 "or start medvis-web with a larger --max-sessions.")
            try:
                port = await self.start_session()
            except Exception as e:  # reported in the page; the launcher goes on
                return self.page(500, "The session did not start", f"{type(e).__name__}: {e}")
        host = request.url.host or self.args.host
        raise web.HTTPFound(f"{request.url.scheme}://{host}:{port}/")

    async def health(self, request):
        return web.Response(text=f"ok {len(self.alive())} sessions\n")

    @staticmethod
    def page(status, title, text):
        body = (f"<!doctype html><title>medvis-web: {html.escape(title)}</title>"
                f"<h1>{html.escape(title)}</h1><p id='medvis-error'>{html.escape(text)}</p>")
        return web.Response(status=status, text=body, content_type="text/html")


def parse_args(argv=None):
    p = argparse.ArgumentParser(
        prog="medvis-web",
        description="A web viewer on vtkMedVisRaycastMapper: open http://HOST:PORT/ in a browser.")
    p.add_argument("--data", required=True, help="the data folder (DICOM series folders and "
                   ".vti/.mha/.mhd/.nrrd/.nhdr/.nii/.nii.gz files under it)")
    p.add_argument("--port", type=int, default=8080, help="the port to listen on (default 8080; "
                   "0: a free one, printed)")
    p.add_argument("--host", default="127.0.0.1",
                   help="the address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--max-sessions", type=int, default=8)
    p.add_argument("--idle-timeout", type=int, default=30,
                   help="seconds a session lives on after its page has gone (default 30)")
    p.add_argument("--start-timeout", type=float, default=90.0)
    args = p.parse_args(argv)
    data = Path(args.data)
    if not data.is_dir():
        p.error(f"--data {args.data}: not a folder")
    args.data = str(data.resolve())
    return args


async def serve(args):
    launcher = Launcher(args)
    app = web.Application()
    app.router.add_get("/", launcher.index)
    app.router.add_get("/healthz", launcher.health)
    runner = web.AppRunner(app, access_log=None)
    await runner.setup()
    site = web.TCPSite(runner, args.host, args.port)
    await site.start()
    port = site._server.sockets[0].getsockname()[1]
    print(f"medvis-web: serving {args.data} at http://{args.host}:{port}/", flush=True)
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    try:
        await stop.wait()
    finally:
        await launcher.stop_all()
        await runner.cleanup()


def main(argv=None):
    args = parse_args(argv)
    asyncio.run(serve(args))
    return 0
