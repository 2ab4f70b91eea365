"""`make bench` runs end to end (a smoke test: it asserts no timings; the benchmark prints them)."""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def quick_output(name, capsys) -> str:
    """What bench/<name>.py prints when its main runs with --quick."""
    spec = importlib.util.spec_from_file_location(name, ROOT / "bench" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.main(["--quick"])
    return capsys.readouterr().out


def test_benchmark_quick_run(capsys):
    out = quick_output("bench_solver", capsys)
    assert "(a) 1 case" in out and "(b) 64 cases" in out and "(e) peak memory" in out and "scaling:" in out
    assert "(d2) heterogeneous batches" in out and "the data set's mix" in out
    assert "(d3) where the mix's time goes" in out and "without slip" in out
    memory = out[out.index("(e) peak memory") :]
    # the memory target (2 x returned + 150 MB) holds: a bound on what a run holds, not a timing
    assert memory.count(": ok") == 5 and "OVER" not in memory


def test_sweep_benchmark_quick_run(capsys):
    """`make bench`'s part (f) runs end to end on small counts (the figures it prints are not asserted)."""
    out = quick_output("bench_sweep", capsys)
    assert "(f1)" in out and "overhead" in out and "(f2)" in out and "driver memory" in out
    assert "(f3) store checksums" in out and "(f4) make dataset" in out


def test_diagnosis_benchmark_quick_run(capsys):
    """`make bench`'s part (g) runs end to end; it exits if the two autocorrelations disagree."""
    out = quick_output("bench_diagnosis", capsys)
    assert "(g)" in out and "(h)" in out and "(j)" in out


def test_sim2real_benchmark_quick_run(capsys):
    """`make bench`'s part (i) runs end to end: a small training set made, trained and used."""
    out = quick_output("bench_sim2real", capsys)
    assert "(i)" in out and "model chosen and fitted" in out
