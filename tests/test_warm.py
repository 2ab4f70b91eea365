"""The fork server of `make figures` (tools/warm.py): a notebook run through it gives the same bytes
as a run in fresh interpreters, it really runs in the server's children, a request from another
environment is refused (and runs cold), and a killed client takes its child with it.

The whole rebuild in tests/test_rebuild.py runs through the server too and must equal the committed
results/; this file checks the server's own contract on one small notebook, cheaply (about 20 s).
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
from bearingmodel.figures import use_style

use_style()
print(bm.defect_frequencies(bm.load_bearing("SKF6205"), 2 * np.pi * 30.0), os.environ.get("PROBE", "none"))

# %%
fig, ax = plt.subplots(figsize=(3, 2))
ax.plot(np.arange(10) ** 2)
plt.show()

# %%
import time

time.sleep(float(os.environ.get("SLEEP", "0")))
"""


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    d = tmp_path_factory.mktemp("warm")
    sock, log = d / "socket", d / "log"
    proc = subprocess.Popen([sys.executable, str(ROOT / "tools" / "warm.py"), "serve", str(sock), str(log)])
    deadline = time.monotonic() + 60
    while not sock.exists():
        assert proc.poll() is None, "the server exited before it listened"
        assert time.monotonic() < deadline, "the server did not listen within 60 s"
        time.sleep(0.05)
    yield d, sock, log
    proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=10)
    assert not sock.exists(), "the server left its socket behind"


def run(d, name, env_extra=None, warm_sock=None, **popen):
    src = d / "probe.py"
    src.write_text(NOTEBOOK)
    env = {k: v for k, v in os.environ.items() if k != "BEARINGMODEL_WARM"}
    env["BEARINGMODEL_RESULTS"] = str(d / "results")
    env.update(env_extra or {})
    if warm_sock:
        env["BEARINGMODEL_WARM"] = str(warm_sock)
    out = d / f"{name}.ipynb"
    cmd = [*RUN, str(src), str(out), "120", KEYS]
    if popen:
        return subprocess.Popen(cmd, env=env, **popen), out
    done = subprocess.run(cmd, env=env, capture_output=True, text=True)
    assert done.returncode == 0, f"{name}: run_notebook.py exited {done.returncode}:\n{done.stderr[-3000:]}"
    return out


def events(log):
    return log.read_text().splitlines() if log.exists() else []


def test_warm_run_is_the_cold_run_byte_for_byte(server):
    d, sock, log = server
    cold = run(d, "cold")
    before = len(events(log))
    warm = run(d, "warm", warm_sock=sock)
    new = events(log)[before:]
    # the runner and its kernel both started as children of the server, and both ended cleanly
    assert sum(" started notebook " in e for e in new) == 1 and sum(" started kernel " in e for e in new) == 1, new
    assert sum(e.endswith("exit 0") for e in new) == 2, new
    assert warm.read_bytes() == cold.read_bytes()


def test_other_environment_is_refused_and_runs_cold(server):
    d, sock, log = server
    cold = run(d, "cold_probe", env_extra={"PROBE": "x"})
    before = len(events(log))
    # NUMBA_NUM_THREADS is read when numba is imported: the server's import holds another value
    other = run(
        d,
        "other",
        env_extra={"PROBE": "x", "NUMBA_NUM_THREADS": "1" if os.environ.get("NUMBA_NUM_THREADS") != "1" else "2"},
        warm_sock=sock,
    )
    new = events(log)[before:]
    # the runner is refused, and so is the kernel the (now cold) runner starts
    assert [e.split(" refused ")[1].split(":")[0] for e in new] == ["notebook", "kernel"], new
    assert all("environment differs from the server's: [('NUMBA_NUM_THREADS'" in e for e in new), new
    assert other.read_bytes() == cold.read_bytes()  # the same notebook, run in fresh interpreters


def test_killed_client_takes_its_child_with_it(server):
    d, sock, log = server
    before = len(events(log))
    proc, _ = run(
        d, "killed", env_extra={"SLEEP": "60"}, warm_sock=sock, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    deadline = time.monotonic() + 60
    while sum(" started kernel " in e for e in events(log)[before:]) == 0:  # the notebook is running
        assert time.monotonic() < deadline, "the kernel did not start within 60 s"
        time.sleep(0.1)
    proc.kill()  # SIGKILL: the runner cannot clean up; the server must notice its socket close
    proc.wait()
    deadline = time.monotonic() + 10
    while not any(" killed pid " in e for e in events(log)[before:]):
        assert time.monotonic() < deadline, f"the server did not kill the orphaned child: {events(log)[before:]}"
        time.sleep(0.05)
    # the runner child went; its kernel's stub then lost its connection too: no child is left
    deadline = time.monotonic() + 10
    while True:
        new = events(log)[before:]
        started = {e.split()[-1] for e in new if " started " in e}
        ended = {e.split(" pid ")[1].split(":")[0] for e in new if " ended pid " in e}
        if started <= ended:
            break
        assert time.monotonic() < deadline, f"children left running: {sorted(started - ended)}; log {new}"
        time.sleep(0.05)
