"""Heterogeneous batches (bearingmodel.model.dynamics): cases that each carry their own slip seed,
defect set, load, speed profile run in one batch, and every case gives the same bits as when it runs
alone, in another order, on another number of threads, or with the angle table cut into other blocks.
The slip deviations the kernel adds are those of kinematics.slip_deviations to the bit, and its own
sine, cosine and small-angle rotation agree with libm to within two units in the last place."""

import math

import numba
import numpy as np
import pytest

import bearingmodel as bm
from bearingmodel.model import dynamics
from bearingmodel.model.kinematics import CAGE, as_profile, slip_deviations

D = bm.Defect.from_mm_deg
LOCATIONS = ("outer", "inner", "ball")


def batch(kind: str, n: int = 12) -> list:
    """n cases that differ in what ``kind`` names (loads differ in all of them)."""
    out = []
    for k in range(n):
        kw = dict(load=250.0 + 40.0 * k, seed=100 + k)
        if kind == "positions":  # one profile, a defect set of its own (race and ball defects)
            kw["defects"] = (D(1.0, 17.0 * k, location=LOCATIONS[k % 3]),)
        elif kind == "seeds":  # one profile, one defect, slip of its own (0.08: the libm branch of large deviations)
            kw["defects"] = (D(1.0, 0.0),)
            kw["slip"] = (0.005, 0.01, 0.02, 0.08)[k % 4]
        elif kind == "sets":  # one to three defects on every race and a ball; with and without slip
            kw["defects"] = (
                D(1.0, 17.0 * k),
                D(0.6, 17.0 * k + 40.0, location="inner"),
                D(0.8, 5.0 * k, location="ball"),
            )[: 1 + k % 3]
            kw["slip"] = 0.02 if k % 2 else 0.0
        elif kind == "speeds":  # a speed of its own (several profiles), slip on two cases of three
            kw["defects"] = (D(1.0, 9.0 * k, location=LOCATIONS[k % 3]),)
            kw["slip"] = 0.01 * (k % 3)
            kw["speed"] = 150.0 + 5.0 * k
        elif kind == "mix":  # everything at once, a ramp among the speeds
            kw["defects"] = (D(0.5 + 0.2 * (k % 4), 23.0 * k, location=LOCATIONS[k % 3]),)
            kw["slip"] = 0.01
            kw["speed"] = bm.LinearRamp(start=120.0, end=200.0, duration=0.1) if k % 4 == 0 else 140.0 + 7.0 * k
        out.append(bm.Case(**kw))
    return out


@pytest.fixture(scope="module")
def rig():
    return bm.load_rig()


def run(rig, cases, integrator, threads, t_end=0.05):
    before = numba.get_num_threads()
    numba.set_num_threads(threads)
    try:
        return bm.simulate(rig, cases, t_end=t_end, outputs=("x", "ay"), integrator=integrator)
    finally:
        numba.set_num_threads(before)


@pytest.mark.parametrize("integrator", ["semi-implicit", "rk4"])
@pytest.mark.parametrize("kind", ["positions", "seeds", "sets", "speeds", "mix"])
def test_a_case_gives_the_same_bits_in_any_batch_and_on_any_number_of_threads(rig, kind, integrator):
    cases = batch(kind)
    # 12 cases on one thread: one case-innermost chunk of all of them
    together = run(rig, cases, integrator, threads=1)
    # reversed and followed by the first nine again, on two threads: chunks of 10 and 11 other cases
    shuffled = run(rig, cases[::-1] + cases[:9], integrator, threads=2)
    n = len(cases)
    for b in range(n):
        np.testing.assert_array_equal(shuffled.x[n - 1 - b], together.x[b], err_msg=f"{kind} case {b}")
        np.testing.assert_array_equal(shuffled.ay[n - 1 - b], together.ay[b], err_msg=f"{kind} case {b}")
    for b in range(9):
        np.testing.assert_array_equal(shuffled.x[n + b], together.x[b], err_msg=f"{kind} case {b}, second copy")
    for b in range(0, n, 3):  # alone: the case-by-case path
        alone = run(rig, cases[b], integrator, threads=1)
        np.testing.assert_array_equal(alone.x[0], together.x[b], err_msg=f"{kind} case {b} alone")
        np.testing.assert_array_equal(alone.ay[0], together.ay[b], err_msg=f"{kind} case {b} alone")


def test_the_angle_table_s_blocks_do_not_change_a_bit(rig, monkeypatch):
    cases = batch("mix")
    whole = run(rig, cases, "semi-implicit", threads=1, t_end=0.1)  # 5,731 steps: one block
    monkeypatch.setattr(dynamics, "TABLE_BYTES", 1)  # the shortest blocks, 1,024 steps: six of them
    cut = run(rig, cases, "semi-implicit", threads=1, t_end=0.1)
    np.testing.assert_array_equal(cut.x, whole.x)
    np.testing.assert_array_equal(cut.ay, whole.ay)


@numba.njit
def _kernel_deviations(table, ang, slp, b, pc, w, out):
    """The deviation delta_i of case b at every step of ``table``, as the kernel computes it."""
    for r in range(table.shape[2]):
        dynamics._slip_frame(table, ang, slp.spacing, r, pc, w)
        for i in range(out.shape[0]):
            out[i, r] = dynamics._slip_delta(slp.coef, int(w[0, 0]), i, b, w[0, 1], w[0, 2], w[0, 3], w[0, 4])


def test_the_kernel_s_slip_deviations_are_slip_deviations_to_the_bit(rig):
    bearing = rig.bearing
    profile = as_profile(bm.LinearRamp(start=100.0, end=300.0, duration=2.0))
    cases = [bm.Case(slip=0.02, seed=7), bm.Case(slip=0.01, seed=8)]
    t = np.arange(0, 20000) * 1e-4
    table = profile.angles(bearing, t)[None]
    slp, _ = dynamics._slip_inputs(bearing, cases, [profile] * 2, t[-1])
    base = 2.0 * math.pi * np.arange(bearing.n_balls) / bearing.n_balls
    ang = dynamics.Angles(base, np.cos(base), np.sin(base), table[None], np.zeros(2, dtype=np.int64))
    for b, case in enumerate(cases):
        out = np.empty((bearing.n_balls, t.size))
        _kernel_deviations(table, ang, slp, b, np.empty((1, 2, bearing.n_balls)), np.empty((1, 5)), out)
        np.testing.assert_array_equal(out, slip_deviations(bearing, case.slip, case.seed, table[0, CAGE]))


@numba.njit
def _sincos_all(x, s, c):
    for k in range(x.size):
        s[k], c[k] = dynamics._sincos(x[k])


@numba.njit
def _rotate_all(th, d, c, s):
    for k in range(th.size):
        c[k], s[k] = dynamics._rotate_small(math.cos(th[k]), math.sin(th[k]), d[k])


def test_the_kernel_s_own_sine_cosine_and_rotation_agree_with_libm():
    rng = np.random.default_rng(3)
    # cage angles of a run: up to the limit of the three-part reduction, and beyond it (libm's)
    x = np.concatenate([rng.uniform(0.0, 10.0, 50000), rng.uniform(0.0, dynamics.SINCOS_LIMIT, 50000), [4e6, 1e7]])
    s, c = np.empty_like(x), np.empty_like(x)
    _sincos_all(x, s, c)
    # 2.3e-16: two units in the last place of a value near 1 (Taylor to r^17 / r^18 on |r| <= pi/4,
    # after a reduction exact to the last place); libm's own error is half of one
    assert np.abs(s - np.sin(x)).max() <= 2.3e-16 and np.abs(c - np.cos(x)).max() <= 2.3e-16
    assert s[-1] == math.sin(1e7) and c[-1] == math.cos(1e7)  # beyond SINCOS_LIMIT: libm itself
    th = rng.uniform(0.0, 2000.0, 100000)
    d = rng.uniform(-dynamics.SMALL_ANGLE, dynamics.SMALL_ANGLE, th.size)
    c, s = np.empty_like(th), np.empty_like(th)
    _rotate_all(th, d, c, s)
    # against the same rotation with libm's cosine and sine of delta (not cos(th + d): th + d rounds
    # away the last bits of d at th ~ 1e3, 1e-13): the series to delta^8 and delta^9 leave below
    # 1e-19 at |delta| <= 0.05, so what differs is rounding, three units in the last place at most
    ct, st = np.cos(th), np.sin(th)
    assert np.abs(c - (ct * np.cos(d) - st * np.sin(d))).max() <= 3.4e-16
    assert np.abs(s - (st * np.cos(d) + ct * np.sin(d))).max() <= 3.4e-16
