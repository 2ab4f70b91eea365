"""Execute one notebook source the way the Makefile does, in one Python process (`make figures`).

    python tools/run_notebook.py SOURCE.py OUTPUT.ipynb TIMEOUT_S EXTRA_KEYS

The same three tools as before, called in-process instead of as three commands (each command
paid its own interpreter start and imports, about 0.8 s per notebook): jupytext turns the
percent-format source into a notebook with the python3 kernel; papermill executes it (working
directory notebooks/, papermill's cell timeout); nbstripout keeps the outputs and the execution
counts and drops the volatile metadata (EXTRA_KEYS, space-separated, as its --extra-keys); then
consecutive stream outputs are merged (tools/coalesce_streams.py). The result is written to
OUTPUT.ipynb; the caller moves it into results/ only when this exits 0.

Under `make figures` a fork server (tools/warm.py) is running: this script then hands its run to a
child of that server, and the kernel starts from it too, with the imports already done.
"""

import logging
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))  # coalesce_streams, warm

import warm  # noqa: E402  (standard library only: cheap to import before the delegation)


def main(source: str, output: str, timeout: str, extra_keys: str) -> None:
    import papermill
    from coalesce_streams import coalesce
    from jupytext.cli import jupytext as jupytext_cli
    from nbstripout._nbstripout import main as nbstripout_main

    src_ipynb = str(Path(output).with_suffix(".src.ipynb"))
    jupytext_cli(["--quiet", "--to", "ipynb", "--set-kernel", "python3", "-o", src_ipynb, source])
    logging.getLogger("papermill").setLevel(logging.WARNING)
    warm_kernels = {"kernel_manager_class": warm.kernel_manager_class()} if os.environ.get(warm.ENV) else {}
    papermill.execute_notebook(
        src_ipynb,
        output,
        kernel_name="python3",
        cwd=str(ROOT / "notebooks"),
        execution_timeout=int(timeout),
        progress_bar=False,
        request_save_on_cell_execute=False,  # written once at the end, not after every cell (0.1-0.3 s each)
        **warm_kernels,
    )
    argv = sys.argv
    sys.argv = ["nbstripout", "--keep-output", "--keep-count", "--extra-keys", extra_keys, output]
    try:
        nbstripout_main()
    except SystemExit as stop:
        if stop.code not in (0, None):
            raise
    finally:
        sys.argv = argv
    coalesce(output)


if __name__ == "__main__":
    code = warm.delegate("notebook", sys.argv[1:5])  # None: no server (or a refusal): run it here
    if code is not None:
        sys.exit(code)
    main(*sys.argv[1:5])
