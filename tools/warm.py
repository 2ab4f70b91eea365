"""A fork server for `make figures`: notebook runs and their kernels start from a warm process.

    python tools/warm.py serve SOCKET [LOG]   (the Makefile's figures target starts and stops it)

Every notebook of `make figures` used to start two fresh interpreters, the runner
(tools/run_notebook.py: papermill, jupytext, nbstripout) and its kernel (ipykernel, then numpy,
scipy, numba with its cached kernels, pandas, matplotlib, bearingmodel): about 4.5 s of imports
per notebook on the reference machine. This server imports all of that once, then forks a child
for each request, which starts with the modules already loaded:

* run_notebook.py, when ``BEARINGMODEL_WARM`` names a live server, hands its arguments, working
  directory, environment and standard streams to the server and waits for the forked child's exit
  code (:func:`delegate`);
* the kernel papermill starts is a stub (:func:`kernel_manager_class` names it instead of
  ``python -m ipykernel_launcher``), which does the same with ``mode="kernel"``: the forked child
  runs ipykernel's own entry point on jupyter's connection file, in a session of its own as a
  fresh kernel is. The stub stays the kernel's process for jupyter_client: it forwards signals to
  the kernel's process group and exits with the kernel's code.

No child outlives what it serves: the server kills a child whose client has gone (its socket
closed), a client whose child or server has gone exits, and every child is killed when the server
dies (Linux's parent-death signal). A failed request never stops the others.

What the children inherit is only imported code, never state a notebook could see: the server
imports modules and does nothing else (matplotlib's backend module is not among them: the kernel
loads it with its first figure, as a fresh one does). No thread runs when it forks, Python's or
native, but a fork-aware allocator's (checked before the first fork). A request whose environment
differs from the server's in anything but the variables of :data:`MAY_DIFFER`, or whose working
directory holds a matplotlibrc, is refused, and the client then runs as before, in a fresh
interpreter. The executed notebooks are byte-identical either way (tests/test_warm.py runs one
both ways; the rebuild of tests/test_rebuild.py runs through the server). Without a server (``make
quick``, one notebook rebuilt by hand) nothing changes. Left as it is: the children run the
package's source as it was when the server started, so an edit during a build reaches only the
next build.

Only the Python standard library is used here: a fork server that hands over file descriptors
(socket.send_fds) and reaps its children with waitpid is what Python's own multiprocessing
"forkserver" does, but that one serves only the process that started it, not the separate
processes make -j starts for each notebook.
"""

from __future__ import annotations

import gc
import json
import os
import select
import signal
import socket
import sys

#: The environment variables a request may hold with other values than the server (make's own,
#: jupyter's for its kernel (JPY_*), this server's name, the results folder, which the package reads
#: when it writes, pytest's): nothing the preloaded imports read.
MAY_DIFFER = ("MAKEFLAGS", "MAKELEVEL", "MFLAGS", "MAKE_TERMOUT", "MAKE_TERMERR", "BEARINGMODEL_WARM",
              "BEARINGMODEL_RESULTS", "PYTEST_CURRENT_TEST", "_", "PWD", "OLDPWD", "SHLVL")  # fmt: skip
#: What the server imports before its first fork.
PRELOAD = (
    "numpy",
    "scipy.signal",
    "scipy.optimize",
    "scipy.interpolate",
    "scipy.stats",
    "pandas",
    "bearingmodel",
    "bearingmodel.diagnosis",
    "bearingmodel.analysis.chaos",
    "bearingmodel.measurement",
    "ipykernel.kernelapp",
    "papermill",
    "jupytext",
    "nbformat",
    "nbstripout",
    "matplotlib.pyplot",
    "bearingmodel.plotting",
)
ENV = "BEARINGMODEL_WARM"
_MAX = 1 << 20


def _compared(env: dict) -> dict:
    return {k: v for k, v in env.items() if not (k in MAY_DIFFER or k.startswith("JPY_"))}


def _send(sock, obj, fds=()) -> None:
    data = json.dumps(obj).encode() + b"\n"
    if fds:
        socket.send_fds(sock, [data], list(fds))
    else:
        sock.sendall(data)


class _Lines:
    """JSON lines from a socket, buffered (two lines may arrive in one read; a timeout loses nothing)."""

    def __init__(self, sock):
        self.sock, self.buf = sock, b""

    def next(self) -> dict | None:
        while b"\n" not in self.buf:
            chunk = self.sock.recv(4096)
            if not chunk:
                return None
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return json.loads(line)


def _signal_group(pid: int, signum: int) -> None:
    """``signum`` to the process group ``pid`` leads (a kernel), else to ``pid`` alone."""
    try:
        if os.getpgid(pid) == pid:
            os.killpg(pid, signum)
        else:
            os.kill(pid, signum)
    except (ProcessLookupError, PermissionError):
        pass


# --- the client side: run_notebook.py and the kernel stub -------------------------------------------


def delegate(mode: str, argv: list[str]) -> int | None:
    """Run ``mode`` ("notebook" or "kernel") with ``argv`` in a child of the server named by
    ``$BEARINGMODEL_WARM``, on this process's standard streams, working directory and environment;
    returns its exit code, or None when there is no server or it refuses (then run it here)."""
    path = os.environ.get(ENV)
    if not path:
        return None
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    lines = _Lines(sock)
    try:
        sock.connect(path)
        _send(sock, {"mode": mode, "argv": argv, "cwd": os.getcwd(), "env": dict(os.environ)}, fds=(0, 1, 2))
        reply = lines.next()
    except (OSError, ValueError):
        sock.close()
        return None
    if not reply or not reply.get("ok"):
        if reply:
            print(f"warm: {reply.get('why')}; starting a fresh interpreter", file=sys.stderr)
        sock.close()
        return None
    pid = reply["pid"]
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, lambda signum, frame: _signal_group(pid, signum))
    parent = os.getppid()
    sock.settimeout(0.5)
    while True:
        try:
            done = lines.next()
            break
        except (InterruptedError, TimeoutError):
            # as a fresh kernel's parent poller: the child goes when the process that started this
            # one is gone (a killed runner leaves no kernel behind)
            if os.getppid() != parent:
                _signal_group(pid, signal.SIGKILL)
                return 1
        except (OSError, ValueError):
            done = None
            break
    sock.close()
    if done is None:  # the server went first: so must its child
        _signal_group(pid, signal.SIGKILL)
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
    """jupyter_client's AsyncKernelManager, starting the kernel through :func:`kernel_stub` when its
    kernel spec is this interpreter's ``python -m ipykernel_launcher ...`` (any other: unchanged)."""
    from jupyter_client.manager import AsyncKernelManager

    class WarmKernelManager(AsyncKernelManager):
        def format_kernel_cmd(self, extra_arguments=None):
            cmd = super().format_kernel_cmd(extra_arguments)
            ours = len(cmd) >= 3 and cmd[1:3] == ["-m", "ipykernel_launcher"]
            if not ours or os.path.realpath(cmd[0]) != os.path.realpath(sys.executable):
                return cmd
            return [sys.executable, os.path.abspath(__file__), "kernel", *cmd[3:]]

    return WarmKernelManager


# --- the server ---------------------------------------------------------------------------------------


def _die_with_parent() -> None:
    """Linux: SIGKILL this process when the server (its parent) dies; elsewhere nothing."""
    if sys.platform.startswith("linux"):
        import ctypes

        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def _child(mode: str, argv: list[str], cwd: str, env: dict, fds: list[int]) -> int:
    _die_with_parent()
    gc.enable()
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
    for s in (signal.SIGTERM, signal.SIGCHLD, signal.SIGHUP):
        signal.signal(s, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if mode == "kernel":
        os.setsid()  # as jupyter_client starts a kernel: a session of its own (signals go to its group)
        # as ipykernel_launcher: the kernel's own init_path puts '' first again
        here = os.path.dirname(os.path.abspath(__file__))
        sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != here]
        sys.argv = [
            os.path.join(os.path.dirname(sys.modules["ipykernel"].__file__), "..", "ipykernel_launcher.py"),
            *argv,
        ]
        from ipykernel import kernelapp

        # the app's default for this was read from the server's environment at its import
        extra = [f"--IPKernelApp.parent_handle={env['JPY_PARENT_PID']}"] if env.get("JPY_PARENT_PID") else []
        kernelapp.launch_new_instance(argv=[*argv, *extra])
        return 0
    import run_notebook

    sys.argv = [run_notebook.__file__, *argv]
    run_notebook.main(*argv)
    return 0


def _run_child(req: dict, fds: list[int]) -> None:
    """In the forked child: run the request and leave with its exit code, whatever happens."""
    code = 1
    try:
        code = _child(req["mode"], req["argv"], req["cwd"], req["env"], fds)
    except SystemExit as e:
        if isinstance(e.code, int) or e.code is None:
            code = e.code or 0
        else:
            print(e.code, file=sys.stderr)
    except BaseException:
        import traceback

        traceback.print_exc()
    finally:
        for f in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):
            try:
                f.flush()
            except BaseException:
                pass
        os._exit(code)


#: Native threads that may run in the server when it forks: jemalloc's background purger (pyarrow's
#: allocator, started when pandas imports pyarrow) is fork-aware (its pthread_atfork handlers leave
#: the child's allocator consistent; the child runs without the purger thread until it needs one).
FORK_AWARE_THREADS = ("jemalloc_bg_thd",)


def _other_threads() -> list[str]:
    """The threads besides the main one, by name (Linux: every thread, Python's or a library's)."""
    try:
        tasks = sorted(os.listdir("/proc/self/task"), key=int)
    except OSError:
        import threading

        return [t.name for t in threading.enumerate()][1:]
    names = []
    for t in tasks[1:]:
        try:
            with open(f"/proc/self/task/{t}/comm") as f:
                names.append(f.read().strip())
        except OSError:
            pass
    return names


def serve(path: str, log: str | None = None) -> None:
    """Listen on the unix socket ``path``; one line per event (child started, refused, ended,
    killed) is appended to ``log`` if given."""
    import importlib
    import time

    def note(text):
        if log:
            with open(log, "a") as f:
                f.write(f"{time.time():.3f} {text}\n")

    stop = []
    signal.signal(signal.SIGTERM, lambda *a: stop.append(1))
    signal.signal(signal.SIGINT, lambda *a: stop.append(1))
    mine = _compared(dict(os.environ))
    parent = os.getppid()
    # listening before the preload: the first clients wait in the backlog instead of starting cold
    if os.path.exists(path):
        os.unlink(path)
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(path)
    listener.listen(64)
    children: dict[int, socket.socket] = {}  # pid -> the client's connection
    killed = set()
    try:  # a failed preload closes the socket: the waiting clients then start cold
        # matplotlib reads MPLBACKEND once, at its import: set it as ipykernel sets it for every kernel
        # before the first import there (IPKernelApp.init_gui_pylab: MPLBACKEND, if unset, is the
        # inline backend). pyplot loads that backend only when the first figure is made, in the kernel.
        os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
        gc.disable()
        for name in PRELOAD:
            importlib.import_module(name)
        gc.collect()
        # the preloaded objects out of the collector's sight: a child's collections do not walk
        # them (nor copy their pages); each child enables the collector again
        gc.freeze()
        if "matplotlib_inline.backend_inline" in sys.modules:
            raise SystemExit("warm: the inline backend was loaded by the preload; it must be loaded in the kernel")
        unsafe = [t for t in _other_threads() if t not in FORK_AWARE_THREADS]
        if unsafe:
            raise SystemExit(f"warm: threads {unsafe} run after the preload: forking would be unsafe")
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # run_notebook, coalesce_streams
        note("ready")
        while not stop and os.getppid() == parent:  # an orphaned server stops (make was killed)
            try:
                ready, _, _ = select.select([listener, *children.values()], [], [], 0.05)
            except InterruptedError:
                continue
            for conn in ready:
                if conn is listener:
                    _accept(listener, children, mine, note)
                    continue
                try:
                    gone = not conn.recv(1, socket.MSG_PEEK)  # a client sends nothing after its request
                except OSError:
                    gone = True
                pid = next(p for p, c in children.items() if c is conn)
                if gone and pid not in killed:  # the client is gone: so must its child be
                    _signal_group(pid, signal.SIGKILL)
                    killed.add(pid)
                    note(f"killed pid {pid}: its client is gone")
            while children:
                pid, status = os.waitpid(-1, os.WNOHANG)
                if pid == 0:
                    break
                conn = children.pop(pid, None)
                killed.discard(pid)
                note(f"ended pid {pid}: exit {os.waitstatus_to_exitcode(status)}")
                if conn is not None:
                    try:
                        _send(conn, {"exit": os.waitstatus_to_exitcode(status)})
                    except OSError:
                        pass
                    conn.close()
    finally:
        for pid in children:
            _signal_group(pid, signal.SIGKILL)
        listener.close()
        if os.path.exists(path):
            os.unlink(path)


def _accept(listener, children: dict, mine: dict, note) -> None:
    """One request: refuse it, or fork its child. A request that fails (its client gone, a bad
    message, no process to be had) is dropped; the server and the other children go on."""
    client, _ = listener.accept()
    fds = []
    try:
        client.settimeout(5.0)  # a client that connects and sends nothing cannot hold the server
        msg, fds, _, _ = socket.recv_fds(client, _MAX, 3)
        while msg and not msg.endswith(b"\n"):  # the rest of a long request
            chunk = client.recv(_MAX)
            if not chunk:
                raise ConnectionError("the client closed mid-request")
            msg += chunk
        req = json.loads(msg)
        theirs = _compared(req["env"])
        why = None
        if theirs != mine:
            keys = sorted(k for k in set(theirs) | set(mine) if theirs.get(k) != mine.get(k))
            why = f"environment differs from the server's in {keys[:6]}"
        elif os.path.exists(os.path.join(req["cwd"], "matplotlibrc")):
            why = f"{req['cwd']} holds a matplotlibrc, which matplotlib reads at its import"
        if why:
            note(f"refused {req['mode']}: {why}")
            _send(client, {"ok": False, "why": why})
            raise ConnectionAbortedError
        try:
            pid = os.fork()
        except OSError as e:
            _send(client, {"ok": False, "why": f"fork failed: {e}"})
            raise ConnectionAbortedError from e
        if pid == 0:
            listener.close()
            for c in children.values():
                c.close()
            client.close()
            _run_child(req, fds)  # never returns
        client.settimeout(None)
        children[pid] = client
        note(f"started {req['mode']} pid {pid}")
        try:
            _send(client, {"ok": True, "pid": pid})
        except OSError:  # the client went meanwhile: the select loop sees its socket closed
            pass
    except (OSError, ValueError, KeyError, TypeError) as e:
        if not isinstance(e, ConnectionAbortedError):
            note(f"dropped a request: {type(e).__name__}: {e}")
        client.close()
    finally:
        for fd in fds:
            os.close(fd)


if __name__ == "__main__":
    if sys.argv[1:2] == ["serve"]:
        serve(sys.argv[2], *sys.argv[3:4])
    elif sys.argv[1:2] == ["kernel"]:
        kernel_stub(sys.argv[2:])
    else:
        raise SystemExit(__doc__)
