"""Time integration of Eqs. 10-11: against a compiled reference, a second integrator, the statics."""

import math
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from bearingmodel import (
    PAPER_DT,
    PAPER_K,
    Case,
    Defect,
    IntegrationDiverged,
    amplitude_spectrum,
    simulate,
    stable_step,
    static_equilibrium,
)

ROOT = Path(__file__).resolve().parents[1]

BENCH = Path(os.environ.get("BEARINGMODEL_BENCH", ROOT.parent / "shared" / "bench"))
ONE_MM = Defect.from_mm_deg(1.0, 0.0)


def bench_cases(n):
    """The cases of shared/bench/limit.c: loads spread over 212..848 N, 1 mm Hermite defect at 0 deg."""
    loads = [424.0] if n == 1 else list(212.0 + (848.0 - 212.0) * np.arange(n) / (n - 1))
    return [Case(load=w, defects=(ONE_MM,)) for w in loads]


@pytest.mark.skipif(
    shutil.which("gcc") is None or not (BENCH / "limit.c").exists(), reason="needs gcc and shared/bench/limit.c"
)
def test_matches_the_compiled_reference_loop(rig, tmp_path):
    """An independent implementation of the same algorithm (C, shared/bench) gives the same mean x."""
    exe = tmp_path / "limit"
    subprocess.run(["gcc", "-O2", "-o", str(exe), str(BENCH / "limit.c"), "-lm"], check=True)
    out = subprocess.run([str(exe), "4", "0.2"], check=True, capture_output=True, text=True).stdout
    ref = float(out.split("checksum")[1])
    r = simulate(rig, bench_cases(4), t_end=0.2, outputs="x")
    # same arithmetic in another compiler: rounding differences only (printed to 10 digits)
    assert r.x[:, 1:].mean() == pytest.approx(ref, rel=1e-8, abs=0)


def test_batched_equals_single_runs(rig):
    cases = [
        Case(load=300.0),
        Case(load=500.0, defects=(Defect.from_mm_deg(0.5, 60.0),)),
        Case(load=424.0, defects=(ONE_MM, Defect.from_mm_deg(1.0, 180.0)), clearance=10e-6),
        Case(load=700.0, stiffness=9.3e9, defects=(Defect.from_mm_deg(1.5, 10.0, shape="half_sine"),)),
    ]
    batch = simulate(rig, cases, t_end=0.05)
    for i, c in enumerate(cases):
        one = simulate(rig, c, t_end=0.05)
        for k in ("x", "y", "vx", "vy", "ax", "ay"):
            a, b = getattr(batch, k)[i], getattr(one, k)[0]
            assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b))  # the same arithmetic: rounding at most


def test_static_equilibrium_is_the_mean_of_a_settled_healthy_run(rig):
    r = simulate(rig, t_end=1.0, outputs=("x", "y")).after(0.6)
    # the static deflection varies with the cage angle; average it over one ball pass
    angles = np.linspace(0, 2 * math.pi / 9, 40, endpoint=False)
    xs = [static_equilibrium(rig.bearing, rig.load, PAPER_K, cage_angle=a).x for a in angles]
    # damping 200 N s/m leaves the rotor nearly at equilibrium: 0.5 % allows the small dynamic part
    assert r.x.mean() == pytest.approx(np.mean(xs), rel=5e-3)
    # y is 0 by the symmetry of the load zone about the load line; the ball pattern, averaged over a
    # window that is not a whole number of ball passes, leaves 3.2e-5 of x (seen)
    assert abs(r.y.mean()) < 1e-3 * r.x.mean()


def _errors(rig, case, integrator, dts, t_end, ref):
    out = []
    for dt in dts:
        x = simulate(rig, case, t_end=t_end, dt=dt, integrator=integrator, outputs="x").x[0]
        out.append(abs(x[-1] - ref[-1]))
    return np.array(out)


@pytest.fixture(scope="module")
def reference(rig):
    """RK4 at 1.25e-7 s over 20 ms, healthy and with the 1 mm defect (x at the last sample)."""
    return {
        n: simulate(rig, c, t_end=0.02, dt=1.25e-7, integrator="rk4", outputs="x").x[0]
        for n, c in (("healthy", Case()), ("defect", Case(defects=(ONE_MM,))))
    }


DTS = [4e-6, 2e-6, 1e-6, 5e-7]


def test_semi_implicit_euler_converges_at_first_order(rig, reference):
    errs = _errors(rig, Case(), "semi-implicit", DTS, 0.02, reference["healthy"])
    orders = np.log2(errs[:-1] / errs[1:])
    # symplectic Euler is first order: measured 1.00-1.01; 0.9..1.1 allows the pre-asymptotic part
    assert np.all((orders > 0.9) & (orders < 1.1)), (errs, orders)
    # and accurate: 2.5e-4 of x at 0.5 us (seen, 2.0e-3 at 4 us); 1e-3 bounds it at four times that
    assert errs[-1] < 1e-3 * abs(reference["healthy"][-1])


def test_with_a_defect_every_fixed_step_method_is_first_order_at_best(rig, reference):
    # The Hermite pulse jumps by the depth at the defect's edges; a fixed step meets an edge at a
    # phase that changes with dt, so the error falls like dt only on average, not monotonically.
    errs = _errors(rig, Case(defects=(ONE_MM,)), "semi-implicit", DTS, 0.02, reference["defect"])
    # seen: the error falls 2.1x over the 8x in dt (not the 8x of first order: the edges' phase), and
    # stays below 3.3e-4 of x; so: it falls by more than 1.5x, and stays below 1e-3 of x
    assert errs[-1] < errs[0] / 1.5 and errs.max() < 1e-3 * abs(reference["defect"][-1]), errs


def test_rk4_reference_is_converged(rig, reference):
    healthy = simulate(rig, Case(), t_end=0.02, dt=2.5e-7, integrator="rk4", outputs="x", every=1).x[0]
    assert abs(healthy[-1] - reference["healthy"][-1]) < 1e-9 * abs(healthy[-1])  # smooth: 4th order
    defect = simulate(rig, Case(defects=(ONE_MM,)), t_end=0.02, dt=2.5e-7, integrator="rk4", outputs="x").x[0]
    # the edges limit RK4 to first order too: halving its step changes x by up to 4e-4 of its
    # range, right after an edge crossing (measured); at the end of the window by < 1e-4
    assert np.max(np.abs(defect - reference["defect"][::2])) < 1e-3 * np.max(np.abs(defect))
    assert abs(defect[-1] - reference["defect"][-1]) < 1e-4 * abs(defect[-1])


def test_forward_euler_at_the_paper_step_stops_with_the_instability(rig):
    with pytest.raises(IntegrationDiverged) as err:
        simulate(rig, t_end=1.0, integrator="forward")
    msg = str(err.value)
    assert "dt = 1.745e-05 s" in msg and "stable step" in msg and "forward" in msg
    bound = stable_step(rig, "forward")
    assert 1e-6 < bound < PAPER_DT  # the paper's step is above the bound: C/k_lin ~ 8e-6 s
    assert f"{bound:.3g}" in msg


def test_forward_euler_below_its_bound_converges(rig, reference):
    errs = _errors(rig, Case(), "forward", DTS, 0.02, reference["healthy"])
    # stable below C/k_lin ~ 8e-6 s and convergent: the error falls at least like dt (1.8x per
    # halving; 3.5-4.4x seen, as the step moves away from the stability bound) ...
    assert np.all(errs[1:] < errs[:-1] / 1.8), errs
    # ... and is below 1 % of x at 0.5 us (0.62 % seen: forward Euler is far less accurate than the
    # semi-implicit method's 0.025 % at the same step)
    assert errs[-1] < 0.01 * abs(reference["healthy"][-1])


def test_large_step_diverges_with_a_clear_error(rig):
    with pytest.raises(IntegrationDiverged, match="semi-implicit"):
        simulate(rig, t_end=0.1, dt=9e-4)


def test_healthy_bearing_shows_bpfo_and_a_defect_raises_it(rig):
    r = simulate(rig, [Case(), Case(defects=(ONE_MM,))], t_end=1.5, outputs="x").after(0.5)
    bpfo = r.info["bpfo"]
    spec = amplitude_spectrum(r.x, r.sample_rate, window="flattop")
    healthy, defect = spec.amplitude_at(bpfo, tolerance=2.0)[0]
    band = (spec.freq > 20) & (spec.freq < 1000)
    floor = np.median(spec.amplitude[0, band])
    # varying compliance: a clear line at BPFO (Sunnersjo 1978), 40 dB or more over the median bin
    # (6e5 times seen: the run has no noise, the floor is the flat-top window's leakage)
    assert healthy > 100 * floor
    # the defect at 0 deg adds its pulse train at BPFO: 2.15x the baseline seen, so a change that
    # cut the defective bearing's line by a tenth fails
    assert defect > 2 * healthy


def test_cage_angle_shift_by_one_ball_spacing_changes_nothing(rig):
    c = Case(defects=(Defect.from_mm_deg(1.0, 30.0),))
    a = simulate(rig, c, t_end=0.1, outputs="x").x[0]
    b = simulate(rig, c, t_end=0.1, outputs="x", cage_angle=2 * math.pi / 9).x[0]
    assert np.max(np.abs(a - b)) < 1e-9 * np.max(np.abs(a))  # identical balls: rounding only


def test_outputs_and_decimation(rig):
    full = simulate(rig, t_end=0.02)
    thin = simulate(rig, t_end=0.02, outputs=("x", "ay"), every=5)
    assert thin.vx is None and thin.y is None
    assert thin.x[0] == pytest.approx(full.x[0, ::5], rel=0, abs=0)
    assert thin.ay[0] == pytest.approx(full.ay[0, ::5], rel=0, abs=0)
    assert thin.t == pytest.approx(full.t[::5], rel=1e-12, abs=0)  # k dt either way: rounding only
    df = full.to_dataframe()
    assert len(df) == full.x.size and set(df.columns) >= {"case", "t", "x", "y", "vx", "vy", "ax", "ay"}


def test_acceleration_is_consistent_with_velocity(rig):
    r = simulate(rig, Case(defects=(ONE_MM,)), t_end=0.05)
    # semi-implicit Euler: v_{k+1} = v_k + dt a_k exactly, but for the rounding of v_{k+1}: eps |v|,
    # at most 7e-18 m/s here (|v| < 0.03 m/s), so 1e-16 absolute (relative to dt a it has no bound
    # where a crosses zero)
    assert np.diff(r.vx[0]) == pytest.approx(PAPER_DT * r.ax[0, :-1], rel=0, abs=1e-16)


def test_results_do_not_depend_on_the_number_of_threads(rig):
    import numba

    cs = bench_cases(5)
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = simulate(rig, cs, t_end=0.05, outputs="x").x
        numba.set_num_threads(before)
        many = simulate(rig, cs, t_end=0.05, outputs="x").x
    finally:
        numba.set_num_threads(before)
    assert np.array_equal(one, many)  # each case's arithmetic is the same in every chunking: to the bit


def test_divergence_in_one_case_names_that_case(rig):
    cs = [Case(load=424.0), Case(load=424.0, stiffness=1e14), Case(load=424.0)]  # case 1: far too stiff for dt
    with pytest.raises(IntegrationDiverged, match=r"in case 1 "):
        simulate(rig, cs, t_end=0.05)


def test_result_case_selects_one_case_by_index(rig):
    r = simulate(rig, bench_cases(3), t_end=0.02, outputs="x")
    assert np.array_equal(r.case(-1).x, r.x[2:3]) and np.array_equal(r.case(0).x, r.x[0:1])
    assert r.case(-3).cases == (r.cases[0],)
    with pytest.raises(ValueError, match="case index"):
        r.case(3)
