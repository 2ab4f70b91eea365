"""Notebook 17's mechanisms and protocol: a preload (negative clearance) against closed forms and
the static solution, the housing force along a mode's axis, and a fit set that nothing else enters."""

import math
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import bearingmodel as bm
from bearingmodel.io import records as bmdata
from bearingmodel.measurement import housing_force, sensor_dt

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "notebooks"))
from studies import comparison as cmp  # noqa: E402
from studies import prediction as pr  # noqa: E402

MIRROR = Path(os.environ.get(bmdata.MIRROR_ENV) or ROOT.parent / "shared" / "data")
needs_mirror = pytest.mark.skipif(
    not (MIRROR / "cwru" / "130.mat").is_file(), reason=f"no data mirror (set {bmdata.MIRROR_ENV})"
)


@pytest.mark.parametrize("gamma", [-10e-6, -2e-6])
def test_a_preloaded_bearing_has_the_closed_form_stiffness_and_every_ball_loaded(bearing, gamma):
    # With gamma < 0 every ball is pressed by -gamma at the centre; a small load W moves the ring by
    # W / k with k = sum (3/2) K (-gamma)^(1/2) cos^2 theta_i = (3/4) Z K (-gamma)^(1/2) (Z >= 3).
    # The first correction is odd in x and cancels over the ball set; the next is of order
    # (x/gamma)^2, below 1e-4 here (x/gamma <= 4e-2).
    K, Z, W = bearing.load_deflection_constant, bearing.n_balls, 1.0
    eq = bm.static_equilibrium(bearing, W, clearance=gamma)
    k = 0.75 * Z * K * math.sqrt(-gamma)
    assert eq.x == pytest.approx(W / k, rel=1e-4)
    # every ball carries about the preload K (-gamma)^(3/2), to first order in x/gamma (1.5 x/|gamma|)
    q0 = K * (-gamma) ** 1.5
    assert np.all(eq.ball_loads > 0)
    assert np.all(np.abs(eq.ball_loads / q0 - 1) <= 1.5 * eq.x / -gamma * 1.01)


def test_a_preloaded_rotor_settles_where_the_static_solution_puts_it(rig):
    # The kernel (a second method) against the static solution: healthy, damped, the rotor's mean
    # position after the transient. The static solution holds ball 1 on the load line, the running
    # set passes through every phase, which moves the mean by about 2.5e-3 here: 5e-3 allowed. The
    # preload's own effect is far larger (x falls by about a quarter from gamma = 0 to -5 um).
    for gamma in (-5e-6, 0.0):
        r = bm.simulate(rig, bm.Case(clearance=gamma), t_end=0.4).after(0.3)
        eq = bm.static_equilibrium(rig.bearing, rig.load, clearance=gamma)
        assert float(r.x[0].mean()) == pytest.approx(eq.x, rel=5e-3)


def test_a_preload_beyond_the_bound_is_refused_by_name():
    with pytest.raises(ValueError, match="clearance"):
        bm.Case(clearance=-60e-6)
    with pytest.raises(ValueError, match="clearance"):
        bm.static_equilibrium(bm.load_bearing(), 100.0, clearance=-60e-6)


def test_the_housing_force_along_an_axis_is_the_projection_of_the_rotor_inertia(rig):
    r = bm.simulate(
        rig,
        [bm.Case(defects=(bm.Defect(position=0.3, width=1e-3),)), bm.Case()],
        t_end=0.05,
        dt=sensor_dt(12000.0),
        outputs=("ax", "ay"),
    )
    M = rig.mass
    assert np.array_equal(housing_force(r), -M * r.ax)  # the load line: the old arithmetic, to the bit
    assert np.allclose(housing_force(r, math.pi / 2), -M * r.ay, rtol=0, atol=1e-12 * np.abs(M * r.ay).max())
    a = np.array([0.4, -1.1])
    want = -M * (r.ax * np.cos(a)[:, None] + r.ay * np.sin(a)[:, None])
    assert np.allclose(housing_force(r, a), want, rtol=1e-14, atol=0)
    ax_only = bm.simulate(rig, bm.Case(), t_end=0.01, outputs=("ax",))
    with pytest.raises(ValueError, match="ay"):
        housing_force(ax_only, 0.5)
    with pytest.raises(ValueError, match="axis"):
        housing_force(r, [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="axis"):
        housing_force(r, 10.0)


def test_the_fit_set_is_declared_once_and_within_the_limits():
    cwru, mfpt = pr.fit_records("CWRU"), pr.fit_records("MFPT")
    assert len(cwru) <= 3 and len(set(cwru)) == len(cwru)
    # MFPT's one record gives both its path and its noise floor (read above the path's band)
    assert mfpt == (pr.FIT_SET["MFPT"]["path"],) == (pr.FIT_SET["MFPT"]["noise"],)
    lo, hi = pr.FIT_SET["MFPT"]["noise_band"]
    assert lo >= 2 * cmp.SENSOR_FITS["mfpt_nice"]["band"][1]
    # within the band every MFPT record holds: below half the lowest rate
    assert hi <= 0.5 * min(float(e["fs_hz"]) for e in bmdata.registry().values() if e["dataset"] == "MFPT")
    # the paths are fitted on the stored paths' records, and the noise read from fit-set records only
    for ds, rig in cmp.DATASET_RIG.items():
        assert {cmp.SENSOR_FITS[rig]["record"], pr.FIT_SET[ds]["noise"]} <= set(pr.fit_records(ds))
    assert pr.FIT_SET["CWRU"]["noise"] == cmp.SENSOR_FITS["cwru_de"]["noise_record"]


def test_predicting_a_fit_set_record_is_refused(rig):
    members = pr.draw_members("CWRU", 2)
    with pytest.raises(ValueError, match="fit set"):
        pr.predict(rig, "CWRU", ["cwru_131", "cwru_144"], members, [None, None])


@needs_mirror
def test_the_fit_reads_only_fit_set_records(monkeypatch):
    monkeypatch.setenv(bmdata.MIRROR_ENV, str(MIRROR))
    read = []
    real = pr.load_record

    def spy(name, *args, **kwargs):
        read.append(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(pr, "load_record", spy)
    members = pr.draw_members("CWRU", 2, seed=3)
    paths, table, fit_rows = pr.fit_members(bm.load_rig("cwru_de"), "CWRU", members, t_end=0.8, t_discard=0.3)
    assert read and set(read) <= set(pr.fit_records("CWRU"))
    assert len(paths) == 2 and set(fit_rows.record) == {"cwru_130", "cwru_144"}
    assert table.kept.dtype == bool


def test_a_member_case_takes_the_pulse_shape_and_turns_only_an_outer_race_defect():
    member = pr.draw_members("CWRU", 1, seed=2).iloc[0]
    angle = math.radians(member.load_angle)
    assert angle > 0.0
    for name, location in (("cwru_145", "outer"), ("cwru_106", "inner"), ("cwru_119", "ball")):
        base = pr.cmp.record_case(name)
        (paper,) = pr.member_case(name, member).defects
        (path,) = pr.member_case(name, member, shape="ball_path").defects
        assert paper.shape == "hermite" and path.shape == "ball_path" and path.location == location
        # the load's direction turns a fixed (outer-race) defect only: position - angle, else unchanged
        expected = base.defects[0].position - (angle if location == "outer" else 0.0)
        assert path.position == paper.position == expected
        assert (path.width, path.depth) == (base.defects[0].width, base.defects[0].depth)


class _Ran(Exception):
    pass


@needs_mirror
def test_the_fit_and_the_prediction_run_the_shape_they_are_given(monkeypatch):
    monkeypatch.setenv(bmdata.MIRROR_ENV, str(MIRROR))
    seen = []

    def run(rig, cases, **kwargs):
        seen.append({d.shape for c in cases for d in c.defects})
        raise _Ran

    monkeypatch.setattr(pr, "simulate", run)
    members = pr.draw_members("CWRU", 2, seed=3)
    rig = bm.load_rig("cwru_de")
    for call in (
        lambda: pr.fit_members(rig, "CWRU", members, shape="ball_path"),
        lambda: pr.predict(rig, "CWRU", ["cwru_131", "cwru_106"], members, [None, None], shape="ball_path"),
        lambda: pr.predict(rig, "CWRU", ["cwru_131"], members, [None, None]),
    ):
        with pytest.raises(_Ran):
            call()
    assert seen == [{"ball_path"}, {"ball_path"}, {"hermite"}]


def test_kept_takes_the_kept_members_with_their_own_paths():
    members = pr.draw_members("CWRU", 4, seed=1)
    table = members.assign(kept=[True, False, True, False])
    got, paths = pr.kept(members, ["p0", "p1", "p2", "p3"], table)
    assert list(got.member) == [0, 2] and paths == ["p0", "p2"]


def test_the_committed_predictions_keep_the_fit_set_apart():
    path = ROOT / "results" / "tables" / "x17_predictions.csv"
    if not path.exists():
        pytest.skip("notebook 17 has not been run")
    t = pd.read_csv(path)
    fit = {r for ds in pr.FIT_SET for r in pr.fit_records(ds)}
    assert not set(t[t.role == "predict"].record) & fit
    assert set(t[t.role == "fit"].record) <= fit
    # the band holds the median member
    assert (t.band_lo <= t.model).all() and (t.model <= t.band_hi).all()


def test_one_path_per_case_is_each_case_through_its_own_path(rig):
    from bearingmodel.measurement import TransferPath, sensor_signal

    r = bm.simulate(
        rig,
        [bm.Case(defects=(bm.Defect(position=0.0, width=1e-3),), seed=s) for s in (1, 2)],
        t_end=0.05,
        dt=sensor_dt(12000.0),
    )
    a, b = TransferPath(3000.0, 0.05, 0.25, noise_density=1e-3), TransferPath(4000.0, 0.02, 0.5, noise_density=2e-3)
    both = sensor_signal(r, [a, b], 12000.0, t_discard=0.01)
    for k, p in enumerate((a, b)):
        alone = sensor_signal(r, p, 12000.0, t_discard=0.01)
        assert np.array_equal(both.acceleration.values[k], alone.acceleration.values[k])  # the same arithmetic
    assert list(both.resonance.values) == [3000.0, 4000.0] and "resonance_Hz" not in both.attrs
    with pytest.raises(ValueError, match="one per case"):
        sensor_signal(r, [a], 12000.0)


def test_the_readme_row_of_notebook_17_says_what_its_tables_say():
    """README: "the 0.007 in outer-race faults at 6:00 and 3:00 within 2x, the larger faults mostly
    too strong (too weak at 12:00), most by more than 3x". Within 2x: the median factor of RMS and
    envelope line of those cells (x17_summary.csv); the rest on every larger CWRU fault's predicted
    RMS and envelope line (x17_predictions.csv): above 1 on nine in ten but at 12:00 ("mostly"),
    below 1 there, and more than half of them beyond the 3x lines."""
    summary, pred = ROOT / "results" / "tables" / "x17_summary.csv", ROOT / "results" / "tables" / "x17_predictions.csv"
    if not summary.exists():
        pytest.skip("notebook 17 has not been run")
    assert (
        "0.007 in outer-race faults at 6:00 and 3:00 within 2x, the larger faults mostly too strong (too weak at 12:00), "
        "most by more than 3x" in (ROOT / "README.md").read_text()
    )
    s = pd.read_csv(summary)
    small = s[
        (s.dataset == "CWRU") & (s.fault == "outer race") & (s.size_in == 0.007) & s.position.isin(["6:00", "3:00"])
    ]
    assert len(small) == 4 and (small.median_factor <= 2.0).all()
    t = pd.read_csv(pred)
    large = t[
        (t.role == "predict") & (t.dataset == "CWRU") & (t.size_in > 0.007) & t.quantity.isin(["rms", "env_line"])
    ]
    top = large.position == "12:00"
    assert len(large) > 0 and (large.ratio[~top] > 1.0).mean() >= 0.9 and (large.ratio[top] < 1.0).all()
    assert (np.maximum(large.ratio, 1.0 / large.ratio) > 3.0).mean() > 0.5


def test_a_sweep_turns_each_case_s_sensor_axis_as_the_force_s_projection(rig, tmp_path):
    # Three cases with the same seed make the same motion; the sensor chain is linear, so the
    # signal along theta is cos(theta) x the signal along the load line + sin(theta) x the one across
    # it: a second method, to rounding (the path's recursion and resample_poly: 1e-12 of the peak).
    from bearingmodel.measurement import TransferPath

    theta = 0.7
    path = TransferPath(3000.0, 0.05, 0.25)
    angles = [0.0, math.pi / 2, theta]
    grid = dict(
        t_end=0.05,
        t_discard=0.01,
        defect=bm.Defect(position=0.0, width=1e-3),
        zipped=True,
        sensor=[path] * 3,
        sensor_axis=angles,
        fs=12000.0,
        seed=[5, 5, 5],
        noise_density=[0.0, 0.0, 0.0],
    )
    ds = bm.sweep(rig, **grid)
    a = ds.acceleration.values
    assert ds["sensor_axis"].values.tolist() == angles
    assert ds.acceleration.attrs["long_name"] == "sensor acceleration along the sensor's axis"
    assert np.abs(a[1]).max() > 1e-3 * np.abs(a[0]).max()  # the force across the load line is there
    np.testing.assert_allclose(a[2], math.cos(theta) * a[0] + math.sin(theta) * a[1], atol=1e-12 * np.abs(a).max())
    # into a store, a case per chunk: each chunk its own slice of the axes, the template's attributes right
    stored = bm.sweep(rig, **grid, store=tmp_path / "store", chunk=1, progress=False)
    assert np.array_equal(stored.acceleration.values, a) and stored["sensor_axis"].values.tolist() == angles
    assert stored.acceleration.attrs["long_name"] == ds.acceleration.attrs["long_name"]
    with pytest.raises(ValueError, match="sensor_axis is the direction"):
        bm.sweep(rig, t_end=0.01, seed=[1], sensor_axis=0.5)
    with pytest.raises(ValueError, match="sensor_axis: a list of 1 angles for 2 cases"):
        bm.sweep(rig, t_end=0.01, seed=[1, 2], sensor=path, fs=12000.0, sensor_axis=[0.5])
    with pytest.raises(ValueError, match="sensor_axis"):
        bm.sweep(rig, t_end=0.01, seed=[1], sensor=path, fs=12000.0, sensor_axis=7.0)


def test_the_data_set_takes_each_case_from_a_kept_cwru_member(tmp_path):
    from studies import dataset

    table = pd.DataFrame(
        {
            "member": [0, 1, 2, 0],
            "load": [100.0, 200.0, 300.0, 400.0],
            "clearance": [1e-6, -2e-6, 3e-6, 4e-6],
            "load_angle": [10.0, 20.0, 30.0, 0.0],
            "mode_axis": [-5.0, 40.0, 0.0, 0.0],
            "slip": [0.011, 0.012, 0.013, 0.014],
            "seed": [1000, 1001, 1002, 1000],
            "resonance_hz": [3400.0, 3401.0, 3402.0, 9000.0],
            "damping_ratio": [0.04, 0.041, 0.042, 0.03],
            "gain_per_kg": [7.0, 8.0, 9.0, 0.01],
            "kept": [True, False, True, True],
            "dataset": ["CWRU", "CWRU", "CWRU", "MFPT"],
        }
    )
    table.to_csv(tmp_path / "m.csv", index=False)
    ensemble = dataset.members(tmp_path / "m.csv")
    assert list(ensemble.member) == [0, 2]  # kept, and CWRU's
    drawn = dataset.design(64, 3, ensemble=ensemble)
    by_member = ensemble.set_index("member")
    assert set(drawn["member"]) == {0, 2}
    for k, m in enumerate(drawn["member"]):
        row = by_member.loc[m]
        for axis in ("load", "clearance", "slip"):
            assert drawn["axes"][axis][k] == row[axis]
        path = drawn["sensor"][k]
        assert (path.gain, path.frequency, path.damping) == (row.gain_per_kg, row.resonance_hz, row.damping_ratio)
        assert drawn["sensor_axis"][k] == pytest.approx(math.radians(row.mode_axis - row.load_angle), abs=1e-15)
    with pytest.raises(FileNotFoundError, match="notebook 17"):
        dataset.members(tmp_path / "missing.csv")
    table.assign(kept=False).to_csv(tmp_path / "none.csv", index=False)
    with pytest.raises(ValueError, match="no CWRU member is kept"):
        dataset.members(tmp_path / "none.csv")
    table.drop(columns="gain_per_kg").to_csv(tmp_path / "short.csv", index=False)
    with pytest.raises(ValueError, match="lacks the columns \\['gain_per_kg'\\]"):
        dataset.members(tmp_path / "short.csv")
    table.assign(kept=[True, None, True, False]).to_csv(tmp_path / "unset.csv", index=False)
    with pytest.raises(ValueError, match="'kept' must be True or False"):
        dataset.members(tmp_path / "unset.csv")


def test_a_small_data_set_runs_each_case_as_its_member_and_its_card_says_so(tmp_path):
    """A store of 8 cases (0.1 s each) from the committed members: each case's path and sensor axis
    are its drawn member's, every defect takes the finite ball's path, the features' envelope band is
    each case's own and the card names the fit records and the band's range."""
    from studies import dataset

    if not (ROOT / "results" / "tables" / dataset.MEMBERS_TABLE).exists():
        pytest.skip("notebook 17 has not been run")
    drawn = dataset.design(8, 0)
    ds = dataset.generate(tmp_path / "s", 8, 0, chunk=4, t_end=0.1, t_discard=0.05)
    assert ds["sensor_axis"].values.tolist() == drawn["sensor_axis"]
    assert ds["gain"].values.tolist() == [p.gain for p in drawn["sensor"]]
    assert ds["load"].values.tolist() == drawn["axes"]["load"]
    assert ds["member"].values.tolist() == drawn["member"].tolist()  # a split can group on it
    shapes = ds["defect_shape"].values[:, 0][ds["n_defects"].values > 0]
    assert set(shapes) == {dataset.SHAPE}
    card = dataset.data_card(tmp_path / "s", "cmd")
    res = ds["resonance"].values
    assert f"{0.6 * res.min():.0f}-{min(1.6 * res.max(), 0.45 * dataset.FS):.0f} Hz over the cases" in card
    assert "record cwru_130 (its band power)" in card and "(cwru_130, cwru_144)" in card
    gains = dataset.members()["gain_per_kg"]  # the members' gains, as the card's opening states their span
    assert f"span a factor of {gains.max() / gains.min():.0f} ({gains.min():.3g} to {gains.max():.3g}" in card
