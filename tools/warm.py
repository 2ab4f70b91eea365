"""A fork server for `make figures`: notebook runs and their kernels start from a warm process.

    python tools/warm.py serve SOCKET [LOG]   (the Makefile's figures target starts and stops it)

Every notebook of `make figures` used to start two fresh interpreters, the runner
(tools/run_notebook.py: papermill, jupytext, nbstripout) and its kernel (ipykernel, then numpy,
scipy, numba with its cached kernels, pandas, bearingmodel), about 4.5 s of imports per notebook on
the reference machine, a third of the whole build. This server imports all of that once, then
forks a child for each request, which starts with the modules already loaded:

* run_notebook.py, when ``BEARINGMODEL_WARM`` names a live server, hands its arguments, working
  directory, environment and standard streams to the server and waits for the forked child's exit
  code (:func:`delegate`);
* the kernel papermill starts is a stub (:class:`WarmKernelManager` names it instead of
  ``python -m ipykernel_launcher``), which does the same with ``mode="kernel"``: the forked child
  runs ipykernel's own entry point on jupyter's connection file. The stub stays the kernel's
  process for jupyter_client: it forwards interrupts and exits with the kernel's code; if it is
  killed, the server kills the kernel.

What the children inherit is only imported code, never state a notebook could see: the server
imports modules and does nothing else (matplotlib's backend module is not among them: the kernel
loads it with its first figure, as a fresh one does; no threads, checked before the first fork). A
request whose environment differs from the server's in any variable an import reads (:data:`PINNED`:
numba, matplotlib, the thread pools, Python's own) is refused, and the client then runs as before,
in a fresh interpreter. The executed notebooks are byte-identical either way (tests/test_warm.py
runs one both ways; the rebuild of tests/test_rebuild.py runs through the server).
Without a server (``make quick``, one notebook rebuilt by hand) nothing changes.

Only the Python standard library is used here: a fork server that hands over file descriptors
(socket.send_fds) and reaps its children with waitpid is what Python's own multiprocessing
"forkserver" does, but that one serves only the process that started it, not the separate
processes make -j starts for each notebook.
"""

from __future__ import annotations

import json
import os
import select
import signal
import socket
import sys

#: Variables read at import time by the preloaded modules (or fixing interpreter-wide state): a
#: request must carry the server's values of every variable with one of these prefixes.
PINNED = ("NUMBA_", "NPY_", "MPL", "OMP_", "OPENBLAS_", "MKL_", "NUMEXPR_", "PYTHON")
#: What the server imports before its first fork (matplotlib stays out: see the module docstring).
PRELOAD = (
    "numpy",
    "scipy.signal",
    "scipy.optimize",
    "scipy.interpolate",
    "scipy.stats",
    "pandas",
    "bearingmodel",
    "bearingmodel.diagnosis",
    "bearingmodel.sensitivity",
    "bearingmodel.sensor",
    "bearingmodel.comparison",
    "ipykernel.kernelapp",
    "papermill",
    "jupytext",
    "nbformat",
    "nbstripout",
    "matplotlib.pyplot",
    "bearingmodel.figures",
)
ENV = "BEARINGMODEL_WARM"
_MAX = 1 << 20


def _pinned(env: dict) -> dict:
    return {k: v for k, v in env.items() if k.startswith(PINNED)}


def _send(sock, obj, fds=()) -> None:
    data = json.dumps(obj).encode() + b"\n"
    if fds:
        socket.send_fds(sock, [data], list(fds))
    else:
        sock.sendall(data)


def _recv_line(sock) -> dict | None:
    buf = b""
    while not buf.endswith(b"\n"):
        chunk = sock.recv(4096)
        if not chunk:
            return None
        buf += chunk
    return json.loads(buf)


# --- the client side: run_notebook.py and the kernel stub -------------------------------------------


def delegate(mode: str, argv: list[str]) -> int | None:
    """Run ``mode`` ("notebook" or "kernel") with ``argv`` in a child of the server named by
    ``$BEARINGMODEL_WARM``, on this process's standard streams, working directory and environment;
    returns its exit code, or None when there is no server or it refuses (then run it here)."""
    path = os.environ.get(ENV)
    if not path:
        return None
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.connect(path)
        _send(sock, {"mode": mode, "argv": argv, "cwd": os.getcwd(), "env": dict(os.environ)}, fds=(0, 1, 2))
        reply = _recv_line(sock)
    except OSError:
        sock.close()
        return None
    if not reply or not reply.get("ok"):
        if reply:
            print(f"warm: {reply.get('why')}; starting a fresh interpreter", file=sys.stderr)
        sock.close()
        return None
    pid = reply["pid"]

    def forward(signum, frame):
        try:
            os.kill(pid, signum)
        except ProcessLookupError:
            pass

    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, forward)
    parent = os.getppid()
    sock.settimeout(0.5)
    while True:
        try:
            done = _recv_line(sock)
            break
        except (InterruptedError, TimeoutError):
            # as a fresh kernel's parent poller: the child goes when the process that started this one
            # is gone (a killed runner leaves no kernel behind)
            if os.getppid() != parent:
                forward(signal.SIGKILL, None)
                return 1
    sock.close()
    if done is None:
        print("warm: the server went away before the child finished", file=sys.stderr)
        return 1
    return int(done["exit"])


def kernel_stub(argv: list[str]) -> None:
    """The kernel process jupyter_client starts: the server's child runs the kernel, else this does."""
    code = delegate("kernel", argv)
    if code is None:
        os.execv(sys.executable, [sys.executable, "-m", "ipykernel_launcher", *argv])
    sys.exit(code)


def kernel_manager_class():
    """jupyter_client's AsyncKernelManager, starting the kernel through :func:`kernel_stub`."""
    from jupyter_client.manager import AsyncKernelManager

    class WarmKernelManager(AsyncKernelManager):
        def format_kernel_cmd(self, extra_arguments=None):
            cmd = super().format_kernel_cmd(extra_arguments)
            # the kernel spec's own command is `python -m ipykernel_launcher -f FILE`: same arguments
            i = cmd.index("ipykernel_launcher")
            return [sys.executable, os.path.abspath(__file__), "kernel", *cmd[i + 1 :]]

    return WarmKernelManager


# --- the server ---------------------------------------------------------------------------------------


def _child(mode: str, argv: list[str], cwd: str, env: dict, fds: list[int]) -> int:
    for i, fd in enumerate(fds[:3]):
        os.dup2(fd, i)
    for fd in fds:
        os.close(fd)
    # new stream objects on the new descriptors, made as the interpreter makes them at start (the
    # server's objects know the server's files: their buffering, whether they can seek)
    sys.stdin = sys.__stdin__ = open(0, encoding="utf-8", closefd=False)
    sys.stdout = sys.__stdout__ = open(1, "w", encoding="utf-8", closefd=False, buffering=1 if os.isatty(1) else -1)
    sys.stderr = sys.__stderr__ = open(2, "w", encoding="utf-8", errors="backslashreplace", closefd=False, buffering=1)
    os.chdir(cwd)
    os.environ.clear()
    os.environ.update(env)
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGCHLD, signal.SIGHUP):
        signal.signal(s, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if mode == "kernel":
        # as ipykernel_launcher: the kernel's own init_path puts '' first again
        sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != os.path.dirname(os.path.abspath(__file__))]
        sys.argv = [
            os.path.join(os.path.dirname(sys.modules["ipykernel"].__file__), "..", "ipykernel_launcher.py"),
            *argv,
        ]
        from ipykernel import kernelapp

        # the app's defaults for these were read from the server's environment at its import
        extra = [f"--IPKernelApp.parent_handle={env['JPY_PARENT_PID']}"] if env.get("JPY_PARENT_PID") else []
        kernelapp.launch_new_instance(argv=[*argv, *extra])
        return 0
    import run_notebook

    sys.argv = [run_notebook.__file__, *argv]
    run_notebook.main(*argv)
    return 0


def serve(path: str, log: str | None = None) -> None:
    """Listen on the unix socket ``path``; one line per event (child started, refused, ended,
    killed) is appended to ``log`` if given."""
    import importlib
    import time

    def note(text):
        if log:
            with open(log, "a") as f:
                f.write(f"{time.time():.3f} {text}\n")

    import threading

    mine = _pinned(dict(os.environ))
    parent = os.getppid()
    # listening before the preload: the first clients wait in the backlog instead of starting cold
    if os.path.exists(path):
        os.unlink(path)
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(path)
    listener.listen(64)
    children: dict[int, socket.socket] = {}  # pid -> the client's connection
    try:  # a failed preload closes the socket: the waiting clients then start cold
        # matplotlib reads MPLBACKEND once, at its import: set it as ipykernel sets it for every kernel
        # before the first import there (kernelapp.IPKernelApp.init_gui_pylab: MPLBACKEND, if unset, is the inline
        # backend). pyplot loads that backend only when the first figure is made, inside the kernel.
        os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
        for name in PRELOAD:
            importlib.import_module(name)
        if "matplotlib_inline.backend_inline" in sys.modules:
            raise SystemExit("warm: the inline backend was loaded by the preload; it must be loaded in the kernel")
        if threading.active_count() != 1:
            raise SystemExit(f"warm: {threading.active_count()} threads after the preload: forking would be unsafe")
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # run_notebook, coalesce_streams
        stop = []
        signal.signal(signal.SIGTERM, lambda *a: stop.append(1))
        signal.signal(signal.SIGINT, lambda *a: stop.append(1))
        while not stop and os.getppid() == parent:  # an orphaned server stops (make was killed)
            try:
                ready, _, _ = select.select([listener, *children.values()], [], [], 0.05)
            except InterruptedError:
                continue
            for conn in ready:
                if conn is listener:
                    client, _ = listener.accept()
                    msg, fds, _, _ = socket.recv_fds(client, _MAX, 3)
                    while not msg.endswith(b"\n"):  # the rest of a long request
                        msg += client.recv(_MAX)
                    req = json.loads(msg)
                    theirs = _pinned(req["env"])
                    if theirs != mine:
                        diff = sorted(set(theirs.items()) ^ set(mine.items()))
                        why = f"environment differs from the server's: {diff[:4]}"
                        note(f"refused {req['mode']}: {why}")
                        _send(client, {"ok": False, "why": why})
                        client.close()
                        for fd in fds:
                            os.close(fd)
                        continue
                    pid = os.fork()
                    if pid == 0:  # the child never returns into this loop: os._exit, whatever happens
                        code = 1
                        try:
                            listener.close()
                            for c in children.values():
                                c.close()
                            client.close()
                            code = _child(req["mode"], req["argv"], req["cwd"], req["env"], fds)
                        except SystemExit as e:
                            code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
                        except BaseException:
                            import traceback

                            traceback.print_exc()
                        finally:
                            for f in (sys.stdout, sys.stderr):
                                try:
                                    f.flush()
                                except BaseException:
                                    pass
                            os._exit(code)
                    for fd in fds:
                        os.close(fd)
                    children[pid] = client
                    note(f"started {req['mode']} pid {pid}")
                    _send(client, {"ok": True, "pid": pid})
                elif not conn.recv(1, socket.MSG_PEEK):  # the client is gone: so must its child be
                    pid = next(p for p, c in children.items() if c is conn)
                    os.kill(pid, signal.SIGKILL)
                    note(f"killed pid {pid}: its client is gone")
            while children:
                pid, status = os.waitpid(-1, os.WNOHANG)
                if pid == 0:
                    break
                conn = children.pop(pid, None)
                note(f"ended pid {pid}: exit {os.waitstatus_to_exitcode(status)}")
                if conn is not None:
                    try:
                        _send(conn, {"exit": os.waitstatus_to_exitcode(status)})
                    except OSError:
                        pass
                    conn.close()
    finally:
        for pid in children:
            os.kill(pid, signal.SIGKILL)
        listener.close()
        if os.path.exists(path):
            os.unlink(path)


if __name__ == "__main__":
    if sys.argv[1:2] == ["serve"]:
        serve(sys.argv[2], *sys.argv[3:4])
    elif sys.argv[1:2] == ["kernel"]:
        kernel_stub(sys.argv[2:])
    else:
        raise SystemExit(__doc__)
