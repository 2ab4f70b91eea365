"""The fork server of `make figures` (tools/warm.py): a notebook run through it gives the same bytes
as a run in fresh interpreters, in the client's environment, and really runs in the server's
children; a failing notebook fails the same way; a request from another environment is refused (and
runs cold); a killed client takes its children with it.

The whole rebuild in tests/test_rebuild.py runs through the server too and must equal the committed
results/; this file checks the server's own contract on one small notebook, cheaply (about 30 s).
"""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RUN = [sys.executable, str(ROOT / "tools" / "run_notebook.py")]
KEYS = "metadata.papermill cell.metadata.papermill metadata.language_info.version cell.metadata.execution"
NOTEBOOK = """# %%
import os
import matplotlib.pyplot as plt
import numpy as np
import bearingmodel as bm
from bearingmodel.plotting import use_style

use_style()
print(bm.defect_frequencies(bm.load_bearing("SKF6205"), 2 * np.pi * 30.0))
print("results folder:", os.environ["BEARINGMODEL_RESULTS"])  # the client's environment, not the server's

# %%
fig, ax = plt.subplots(figsize=(3, 2))
ax.plot(np.arange(10) ** 2)
plt.show()

# %%
import time

time.sleep({sleep})
print(1 / {divisor})
"""


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    d = tmp_path_factory.mktemp("warm")
    sock, log = d / "socket", d / "log"
    env = {k: v for k, v in os.environ.items() if k != "BEARINGMODEL_WARM"}
    env["BEARINGMODEL_RESULTS"] = str(d / "the-servers-own")  # read when a notebook writes: may differ
    proc = subprocess.Popen([sys.executable, str(ROOT / "tools" / "warm.py"), "serve", str(sock), str(log)], env=env)
    deadline = time.monotonic() + 60
    while not sock.exists():
        assert proc.poll() is None, "the server exited before it listened"
        assert time.monotonic() < deadline, "the server did not listen within 60 s"
        time.sleep(0.05)
    yield d, sock, log
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(timeout=10)
    finally:
        proc.kill()
    assert not sock.exists(), "the server left its socket behind"


def source(d, sleep=0, divisor=1):
    src = d / f"probe_{sleep}_{divisor}.py"
    src.write_text(NOTEBOOK.format(sleep=sleep, divisor=divisor))
    return src


def run(d, name, src, env_extra=None, warm_sock=None, popen=False):
    """run_notebook.py on ``src``, cold or through the server; (exit code, stderr, output path)."""
    env = {k: v for k, v in os.environ.items() if k != "BEARINGMODEL_WARM"}
    env["BEARINGMODEL_RESULTS"] = str(d / "results")
    env.update(env_extra or {})
    if warm_sock:
        env["BEARINGMODEL_WARM"] = str(warm_sock)
    out = d / f"{name}.ipynb"
    cmd = [*RUN, str(src), str(out), "120", KEYS]
    if popen:
        return subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    done = subprocess.run(cmd, env=env, capture_output=True, text=True)
    return done.returncode, done.stderr, out


def ran(d, name, src, **kw):
    """The output of a run that must succeed."""
    code, err, out = run(d, name, src, **kw)
    assert code == 0, f"{name}: run_notebook.py exited {code}:\n{err[-3000:]}"
    return out


def events(log, since=0):
    return (log.read_text().splitlines() if log.exists() else [])[since:]


def test_warm_run_is_the_cold_run_byte_for_byte(server):
    d, sock, log = server
    src = source(d)
    cold = ran(d, "cold", src)
    before = len(events(log))
    warm = ran(d, "warm", src, warm_sock=sock)
    new = events(log, before)
    # the runner and its kernel both started as children of the server, and both ended cleanly
    assert sum(" started notebook " in e for e in new) == 1 and sum(" started kernel " in e for e in new) == 1, new
    assert sum(e.endswith("exit 0") for e in new) == 2, new
    # the same bytes, among them the client's results folder (the server's is another)
    assert warm.read_bytes() == cold.read_bytes()
    assert str(d / "results") in warm.read_text()


def test_a_failing_notebook_fails_through_the_server_as_it_does_cold(server):
    d, sock, log = server
    src = source(d, divisor=0)
    cold_code, cold_err, _ = run(d, "cold_fail", src)
    before = len(events(log))
    code, err, _ = run(d, "warm_fail", src, warm_sock=sock)
    assert cold_code != 0 and code == cold_code  # make then keeps the notebook out of results/
    assert "ZeroDivisionError" in cold_err and "ZeroDivisionError" in err
    new = events(log, before)
    assert any(" started notebook " in e for e in new) and any(e.endswith(f"exit {code}") for e in new), new


def test_other_environment_is_refused_and_runs_cold(server):
    d, sock, log = server
    src = source(d)
    cold = ran(d, "cold_other", src)
    before = len(events(log))
    # NUMBA_NUM_THREADS is read when numba is imported: the server's import holds another value
    other_threads = "1" if os.environ.get("NUMBA_NUM_THREADS") != "1" else "2"
    other = ran(d, "other", src, env_extra={"NUMBA_NUM_THREADS": other_threads}, warm_sock=sock)
    new = events(log, before)
    # the runner is refused, and so is the kernel the (now cold) runner starts
    assert [e.split(" refused ")[1].split(":")[0] for e in new] == ["notebook", "kernel"], new
    assert all("environment differs from the server's in ['NUMBA_NUM_THREADS']" in e for e in new), new
    assert other.read_bytes() == cold.read_bytes()  # the same notebook, run in fresh interpreters


def test_killed_client_takes_its_children_with_it(server):
    d, sock, log = server
    before = len(events(log))
    proc = run(d, "killed", source(d, sleep=60), warm_sock=sock, popen=True)
    deadline = time.monotonic() + 60
    while not any(" started kernel " in e for e in events(log, before)):  # the notebook is running
        assert time.monotonic() < deadline, "the kernel did not start within 60 s"
        time.sleep(0.1)
    proc.kill()  # SIGKILL: the runner cannot clean up; the server must notice its socket close
    proc.wait()
    deadline = time.monotonic() + 15
    while True:  # the runner child is killed; its kernel's stub then loses its parent and goes too
        new = events(log, before)
        started = {e.split()[-1] for e in new if " started " in e}
        ended = {e.split(" pid ")[1].split(":")[0] for e in new if " ended pid " in e}
        if started and started <= ended:
            break
        assert time.monotonic() < deadline, f"children left running: {sorted(started - ended)}; log {new}"
        time.sleep(0.05)
    assert any(" killed pid " in e for e in new), new
