"""Every bad input is refused with a ValueError naming the parameter, the value and the range."""

import math

import pytest

from bearingmodel import Bearing, Case, Defect, Rig, amplitude_spectrum, load_bearing, simulate

GOOD = dict(ball_diameter=7.94e-3, pitch_diameter=39.04e-3, n_balls=9, clearance=20e-6)


@pytest.mark.parametrize(
    "field,value",
    [
        ("ball_diameter", 0.0),
        ("ball_diameter", -1e-3),
        ("ball_diameter", math.nan),
        ("ball_diameter", math.inf),
        ("pitch_diameter", 0.0),
        ("pitch_diameter", math.nan),
        ("n_balls", 0),
        ("n_balls", 2.5),
        ("n_balls", "9"),
        ("clearance", -1e-6),
        ("clearance", math.nan),
        ("ball_diameter", "7.94"),
    ],
)
def test_bad_geometry(field, value):
    with pytest.raises(ValueError, match=field):
        Bearing(**{**GOOD, field: value})


def test_ball_not_smaller_than_pitch_diameter():
    with pytest.raises(ValueError, match=r"ball_diameter .* smaller than pitch_diameter"):
        Bearing(**{**GOOD, "ball_diameter": 39.04e-3})
    with pytest.raises(ValueError, match="n_balls"):
        Bearing(**{**GOOD, "n_balls": 20})  # 20 balls of 7.94 mm do not fit on 39.04 mm


@pytest.mark.parametrize(
    "field,value",
    [
        ("mass", 0.0),
        ("mass", -4.0),
        ("mass", math.nan),
        ("shaft_speed", 0.0),
        ("shaft_speed", math.inf),
        ("damping", -1.0),
        ("load", -10.0),
    ],
)
def test_bad_rig(bearing, field, value):
    good = dict(bearing=bearing, mass=4.0, damping=200.0, load=424.0, shaft_speed=251.3)
    with pytest.raises(ValueError, match=field):
        Rig(**{**good, field: value})


@pytest.mark.parametrize(
    "kwargs,name",
    [
        (dict(dt=0.0), "dt"),
        (dict(dt=-1e-5), "dt"),
        (dict(dt=math.nan), "dt"),
        (dict(dt=math.inf), "dt"),
        (dict(t_end=1e-3), "t_end"),
        (dict(t_end=math.nan), "t_end"),
        (dict(stiffness=0.0), "stiffness"),
        (dict(integrator="euler"), "integrator"),
        (dict(every=0), "every"),
        (dict(outputs=("z",)), "outputs"),
    ],
)
def test_bad_simulation_arguments(rig, kwargs, name):
    args = dict(t_end=0.05)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        simulate(rig, **args)


def test_run_shorter_than_one_ball_pass(rig):
    with pytest.raises(ValueError, match=r"t_end = .* shorter than one ball pass"):
        simulate(rig, t_end=0.5 / 143.39)


@pytest.mark.parametrize(
    "kwargs,name",
    [
        (dict(width=0.0), "width"),
        (dict(width=-1e-3), "width"),
        (dict(width=math.nan), "width"),
        (dict(depth=-1e-6), "depth"),
        (dict(shape="square"), "shape"),
        (dict(position=math.inf), "position"),
    ],
)
def test_bad_defect(kwargs, name):
    args = dict(position=0.0, width=1e-3)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        Defect(**args)


def test_defect_wider_than_the_ball_spacing_is_refused(rig):
    wide = Defect(position=0.0, width=17e-3, depth=10e-6)  # ball spacing on the raceway: 16.4 mm
    with pytest.raises(ValueError, match=r"defect width = 0.017 m .*ball spacing"):
        simulate(rig, Case(defects=(wide,)), t_end=0.05)


def test_bad_case_and_names(rig):
    with pytest.raises(ValueError, match="load"):
        Case(load=-1.0)
    with pytest.raises(ValueError, match="clearance"):
        Case(clearance=-1e-4)  # below the largest preload allowed (-50 um)
    with pytest.raises(ValueError, match="cases"):
        simulate(rig, [], t_end=0.05)
    with pytest.raises(ValueError, match="bearing name"):
        load_bearing("SKF9999")


def test_bad_signals():
    with pytest.raises(ValueError, match="NaN"):
        amplitude_spectrum([0.0, 1.0, math.nan] * 10, 1000.0)
    with pytest.raises(ValueError, match="fs"):
        amplitude_spectrum([0.0, 1.0] * 10, -1.0)


def test_an_empty_or_complex_signal_is_refused_by_name():
    """diagnose and the kurtogram on an empty signal (once a ZeroDivisionError) and on a complex one
    (once cast to its real part with a warning): each a ValueError naming the signal."""
    import numpy as np

    from bearingmodel import diagnosis as dg
    from bearingmodel.signal import fast_kurtogram

    bearing = load_bearing("SKF6205")
    calls = (lambda x: dg.diagnose(x, 12000.0, bearing, 188.0), lambda x: fast_kurtogram(x, 12000.0))
    for call in calls:
        with pytest.raises(ValueError, match="signal is empty"):
            call(np.array([]))
        with pytest.raises(ValueError, match="signal must be real; got a complex array"):
            call(np.ones(12000) + 1j)


@pytest.mark.parametrize(
    "call,match",
    [
        (lambda rig: simulate(rig, t_end=0.05, cage_angle=math.inf), "cage_angle"),
        (lambda rig: simulate(rig, [424.0], t_end=0.05), "got a float"),
        (lambda rig: Case(defects=[1.0, 2.0]), "defects must hold Defect objects; got float"),
        (lambda rig: amplitude_spectrum([1.0, 2.0], 1000.0), "signal length = 2 samples"),
        (lambda rig: rig.with_(mass=0.0), "mass"),
    ],
)
def test_more_hostile_inputs_of_the_readme_table(rig, call, match):
    with pytest.raises(ValueError, match=match):
        call(rig)
