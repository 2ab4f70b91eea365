"""The sensitivity check (issue 14): regular and chaotic systems told apart, Lyapunov exponents
against a closed form (damped linear oscillator, the rotor's own decay) and a published value
(Ueda's Duffing oscillator)."""

import functools
import math

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import solve_ivp

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.model.dynamics import PAPER_DT


def test_benettin_gives_the_decay_rate_of_a_damped_linear_oscillator():
    w, zeta = 2 * math.pi * 3.0, 0.05
    wd = w * math.sqrt(1 - zeta**2)
    T = 2 * math.pi / wd  # over one damped period every state shrinks by exp(-zeta w T), whatever its direction

    def advance(s, k):
        r = solve_ivp(lambda t, y: [y[1], -2 * zeta * w * y[1] - w * w * y[0]], (0, T), s, rtol=1e-11, atol=1e-14)
        return r.y[:, -1]

    out = sv.benettin(advance, [1.0, 0.0], [1e-6, 0.0], T, 20, [1.0, w])
    # exact for a linear system renormalised over whole damped periods, but for solve_ivp's rtol of
    # 1e-11 (3e-11 seen)
    assert out["rate"] == pytest.approx(-zeta * w, rel=1e-8)
    t = np.linspace(0, 5, 500)  # twins of a linear system: their distance decays, it never grows
    d = 1e-9 * np.exp(-zeta * w * t) * np.abs(np.cos(wd * t)) + 1e-12
    assert sv.classify(d, 1e-9) == "regular"


def test_the_largest_lyapunov_exponent_of_uedas_duffing_oscillator_is_the_published_one():
    """x'' + 0.05 x' + x^3 = 7.5 cos t (Ueda 1979): 0.0999 (Sprott 2001, p. 429). The issue asks for
    20 %; 200 forcing periods give it to about 4 %, with a standard error of 10 %."""

    def rhs(t, s):
        return [s[1], -0.05 * s[1] - s[0] ** 3 + 7.5 * math.cos(t)]

    T = 2 * math.pi
    s0 = solve_ivp(rhs, (0, 100 * T), [2.5, 0.0], method="DOP853", rtol=1e-10, atol=1e-12).y[:, -1]

    def advance(s, k):
        t0 = (100 + k) * T
        return solve_ivp(rhs, (t0, t0 + T), s, method="DOP853", rtol=1e-10, atol=1e-12).y[:, -1]

    out = sv.benettin(advance, s0, [1e-8, 0.0], T, 200, [1.0, 1.0])
    assert out["rate"] == pytest.approx(0.0999, rel=0.2)
    assert out["rate"] - 3 * out["stderr"] > 0  # and it is told from zero


def test_a_restarted_run_continues_the_one_it_was_cut_from(rig):
    """lyapunov restarts the model from a state with the cage angle carried on: the continuation
    must be the uninterrupted run (to rounding: the cage angle is w_c t in one, w_c t0 + w_c t' in
    the other)."""
    c = bm.Case(defects=(bm.Defect.from_mm_deg(1.0, 0.0),))
    out = ("x", "y", "vx", "vy")
    full = bm.simulate(rig, c, t_end=0.1, outputs=out)
    n = int(round(0.0503 / PAPER_DT))  # lyapunov cuts at whole steps, as here
    a = bm.simulate(rig, c, t_end=n * PAPER_DT, outputs=out)
    wc = bm.cage_speed(rig.bearing, rig.shaft_speed)
    b = bm.simulate(
        rig,
        c,
        t_end=0.1 - n * PAPER_DT,
        cage_angle=wc * n * PAPER_DT,
        x0=float(a.x[0, -1]),
        y0=float(a.y[0, -1]),
        v0=(float(a.vx[0, -1]), float(a.vy[0, -1])),
        outputs=out,
    )
    m = b.x.shape[1]
    for k in out:  # every component of the state, to rounding
        ref = getattr(full, k)[0]
        assert np.allclose(getattr(b, k)[0], ref[n : n + m], rtol=0, atol=1e-9 * ref.std()), k


def test_the_healthy_rig_is_regular_and_decays_at_the_rotors_own_rate(rig):
    r = sv.lyapunov(rig, bm.Case(), t_settle=0.5, segment=0.02, n_segments=30)
    # a periodic response whose linearisation is oscillatory: its neighbours approach it at the
    # damping's rate C / (2 M), 25 1/s here (the bound all regular orbits' exponents lie above)
    assert r["verdict"] == "regular"
    # the rate's standard error over its 30 segments is 2.7 % of it (0.69 1/s; 0.08 % off seen):
    # 5 % is about two standard errors
    assert r["rate"] == pytest.approx(-rig.damping / (2 * rig.mass), rel=0.05)
    twins = sv.twin_runs(rig, bm.Case(), t_end=1.0, t_settle=0.5)
    assert twins["state"]["verdict"] == twins["cage"]["verdict"] == "regular"


def test_the_paper_k_cases_the_issue_measured_are_told_apart(rig):
    """Issue 14: the 1.5 mm defect at 0 deg with the paper's K is chaotic (RMS 15-20 um for
    perturbations of 1e-12), the 1 mm one is regular."""
    big = bm.Case(defects=(bm.Defect.from_mm_deg(1.5, 0.0),))
    small = bm.Case(defects=(bm.Defect.from_mm_deg(1.0, 0.0),))
    assert sv.lyapunov(rig, big, t_settle=0.5, segment=0.02, n_segments=30)["verdict"] == "sensitive"
    assert sv.lyapunov(rig, small, t_settle=0.5, segment=0.02, n_segments=30)["verdict"] == "regular"
    assert sv.twin_runs(rig, big, t_end=1.0)["state"]["verdict"] == "sensitive"
    assert sv.twin_runs(rig, small, t_end=1.0)["state"]["verdict"] == "regular"


def test_cases_lyapunov_cannot_restart_are_refused_by_name(rig):
    inner = bm.Case(defects=(bm.Defect.from_mm_deg(1.0, 0.0, location="inner"),))
    with pytest.raises(ValueError, match="outer-race"):
        sv.lyapunov(rig, inner, t_settle=0.2, segment=0.02, n_segments=2)
    with pytest.raises(ValueError, match="v0"):
        bm.simulate(rig, bm.Case(), t_end=0.01, v0=(0.0,))


def test_an_ensemble_runs_in_one_batch_its_members_as_they_would_alone(rig):
    c = bm.Case(defects=(bm.Defect.from_mm_deg(1.5, 0.0),))
    members = sv.ensemble(c, 4, eps=1e-9)
    assert members[0].x0 == 1e-6 and len({m.x0 for m in members}) == 4  # the first member is the case itself
    batch = bm.simulate(rig, members, t_end=0.3, outputs=("x",))
    alone = bm.simulate(rig, members[2], t_end=0.3, outputs=("x",))
    assert np.array_equal(batch.x[2], alone.x[0])  # a member's start is its own, to the bit
    assert np.array_equal(batch.x[0], bm.simulate(rig, c, t_end=0.3, outputs=("x",)).x[0])
    ds = batch.to_xarray()
    assert np.array_equal(ds["x0"].values, [m.x0 for m in members])  # stored as given (they differ by 1e-9)
    assert [m.x0 for m in bm.cases_from_dataset(ds)] == pytest.approx([m.x0 for m in members], rel=1e-15, abs=0)
    st = sv.ensemble_stats([1.0, 2.0, 3.0, 4.0])
    assert st["mean"] == 2.5 and st["stderr"] == pytest.approx(np.std([1, 2, 3, 4], ddof=1) / 2, rel=1e-12)


def test_a_cases_own_start_is_not_imposed_on_the_restarts_or_the_twins(rig):
    """An ensemble member carries its own x0: the restarts and twins must start where they are put."""
    member = sv.ensemble(bm.Case(defects=(bm.Defect.from_mm_deg(1.5, 0.0),)), 3)[1]
    assert sv.lyapunov(rig, member, t_settle=0.5, segment=0.02, n_segments=12)["verdict"] == "sensitive"
    assert sv.twin_runs(rig, member, t_end=1.0)["state"]["verdict"] == "sensitive"


def test_the_verdict_has_three_outcomes():
    assert sv.verdict(10.0, 1.0) == "sensitive"
    assert sv.verdict(-10.0, 1.0) == "regular"
    assert sv.verdict(2.0, 1.0) == "marginal"


def test_the_velocity_scale_follows_the_stiffness_the_run_uses(rig):
    """twin_runs and lyapunov take the call's stiffness= (notebook 15's Hertz-K map): omega_n of the
    velocity scale must be that K's, not the bearing's."""
    k_h = bm.bearing_stiffness(rig.bearing)
    s = sv.lyapunov(rig, bm.Case(), t_settle=0.2, segment=0.02, n_segments=6, stiffness=k_h)["scales"]
    # the same formula: rounding only
    assert s[2] / s[0] == pytest.approx(bm.linearised_rotor(rig, rig.load, k_h).omega_n, rel=1e-12)
    # omega_n grows with K and the Hertz K is 5.9 times the paper's: the two differ by 78 %
    assert s[2] / s[0] != pytest.approx(bm.linearised_rotor(rig, rig.load).omega_n, rel=1e-3)


def test_the_batched_check_gives_the_twin_runs_of_each_case_to_the_bit(rig):
    """check runs all cases and their twins in two batched calls; each case's arithmetic does not
    depend on the batch, so its growth is exactly the one twin_runs finds for the case alone."""
    cases = [bm.Case(defects=(bm.Defect.from_mm_deg(w, 0.0),)) for w in (1.0, 1.5)]
    batch = sv.check(rig, cases, t_end=1.0, t_settle=0.5)
    for i, c in enumerate(cases):
        alone = sv.twin_runs(rig, c, t_end=1.0, t_settle=0.5)
        for name in ("state", "cage"):
            tw = alone[name]
            assert batch[f"growth_{name}"][i] == tw["d"][tw["t"] >= 0.01].max() / tw["d0"]
    assert list(batch.verdict) == ["regular", "sensitive"]


def test_a_check_on_the_run_at_hand_runs_only_the_twins_and_gives_the_same_verdicts(rig, monkeypatch):
    """check(base=run): the base run is not made again (the kernel integrates 2 of the 3 runs per
    case: counted), and every growth equals, to the bit, the one of the check that runs its own
    base (the kernel does each case's arithmetic independently of the batch). A base of another
    step or another case set is refused, naming what differs."""
    cases = [bm.Case(label="healthy"), bm.Case(defects=(bm.Defect.from_mm_deg(1.5, 0.0),), label="outer")]
    run = bm.simulate(rig, cases, t_end=1.0)
    alone = sv.check(rig, cases, t_end=1.0, t_settle=0.5)
    counted = []
    real = sv.simulate  # the simulate the chaos checks call

    @functools.wraps(real)  # describe() binds simulate's signature
    def counting(rig_, cases_, **kw):
        counted.append(len(cases_))
        return real(rig_, cases_, **kw)

    monkeypatch.setattr(sv, "simulate", counting)
    reused = sv.check(rig, cases, t_end=1.0, t_settle=0.5, base=run)
    assert sum(counted) == 2 * len(cases)  # the state twins and the cage twins, not the base again
    pd.testing.assert_frame_equal(reused, alone, check_exact=True)
    monkeypatch.setattr(sv, "simulate", real)
    with pytest.raises(ValueError, match="dt"):
        sv.check(rig, cases, t_end=1.0, base=bm.simulate(rig, cases, t_end=1.0, dt=0.5 * PAPER_DT))
    with pytest.raises(ValueError, match="cases"):
        sv.check(rig, cases[::-1], t_end=1.0, base=run)


def test_checked_measures_keep_a_regular_run_and_average_a_sensitive_cases_members(rig):
    """A second way to the same numbers: the regular case's RMS is its one run's; the sensitive
    case's is the mean (and SD) over the members of sensitivity.ensemble, run here on their own."""
    ds = bm.sweep(
        rig,
        t_end=1.5,
        t_discard=0.5,
        defect=bm.Defect.from_mm_deg(1.0, 0.0),
        width=[1.0e-3, 1.5e-3],
        simulate_kwargs=dict(outputs=("x",)),
    )

    def rms(d):
        return pd.DataFrame({"x_rms_m": d["x"].values.std(axis=1)})

    m = sv.checked_measures(rig, ds, rms, t_end=1.5, t_discard=0.5, members=8, simulate_kwargs=dict(outputs=("x",)))
    assert list(m.sensitivity) == ["regular", "sensitive"] and list(m.members) == [1, 8]
    # a regular case keeps its run's measure: the same std, to rounding
    assert m.x_rms_m[0] == pytest.approx(ds["x"].values[0].std(), rel=1e-13, abs=0) and m.x_rms_m_sd[0] == 0.0
    c = bm.Case(defects=(bm.Defect.from_mm_deg(1.5, 0.0),))
    runs = bm.simulate(rig, sv.ensemble(c, 8), t_end=1.5, outputs=("x",)).after(0.5).x.std(axis=1)
    # the same members, run to the bit alike: the mean to rounding, the SD to rounding amplified by
    # mean / SD (below 100: the last line), hence 1e-9
    assert m.x_rms_m[1] == pytest.approx(runs.mean(), rel=1e-12, abs=0)
    assert m.x_rms_m_sd[1] == pytest.approx(runs.std(ddof=1), rel=1e-9, abs=0)
    assert m.x_rms_m_sd[1] > 0.01 * m.x_rms_m[1]  # the members do scatter: the case is chaotic


def test_checked_measures_reads_the_runs_settings_and_orders_its_ensembles(rig):
    """A run with a call-level step, stiffness, cage angle, start and speed, checked without
    restating any of them: each regular case keeps its run's measure, and each sensitive case's
    mean, SD and standard error equal those of its members run on their own with the same settings
    (two sensitive cases between regular ones: the means must land on the right rows)."""
    settings = dict(dt=1.5e-5, stiffness=1.2 * bm.PAPER_K, cage_angle=0.3, x0=2e-6, speed=1.05 * rig.shaft_speed)
    widths = (1.0, 1.6, 0.5, 1.5)
    cases = [bm.Case(defects=(bm.Defect.from_mm_deg(w, 0.0),)) for w in widths]
    run = bm.simulate(rig, cases, t_end=1.5, outputs=("x",), **settings).after(0.5)

    def rms(r):
        return pd.DataFrame({"x_rms_m": r.x.std(axis=1)})

    m = sv.checked_measures(rig, run, rms, members=4)
    assert list(m.sensitivity) == ["regular", "sensitive", "regular", "sensitive"]
    for i in (0, 2):
        assert m.x_rms_m[i] == pytest.approx(run.x[i].std(), rel=1e-12, abs=0) and m.members[i] == 1  # as above
    for i in (1, 3):
        alone = bm.simulate(rig, sv.ensemble(cases[i], 4, x0=settings["x0"]), t_end=1.5, outputs=("x",), **settings)
        v = alone.after(0.5).x.std(axis=1)
        # as in the test above: the same runs, so rounding (amplified by mean / SD in the SD and SE)
        assert m.x_rms_m[i] == pytest.approx(v.mean(), rel=1e-12, abs=0)
        assert m.x_rms_m_sd[i] == pytest.approx(v.std(ddof=1), rel=1e-9, abs=0)
        assert m.x_rms_m_se[i] == pytest.approx(v.std(ddof=1) / 2.0, rel=1e-9, abs=0)  # SD / sqrt(4)
        assert m.members[i] == 4


def test_an_ensemble_from_a_start_at_rest_still_spreads():
    members = sv.ensemble(bm.Case(x0=0.0), 4)
    assert [c.x0 for c in members][0] == 0.0 and len({c.x0 for c in members}) == 4
