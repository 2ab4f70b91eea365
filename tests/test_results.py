"""Labelled results (xarray) and sweeps, and the user's own bearing tables."""

import math
import re
from pathlib import Path

import numpy as np
import pytest

from bearingmodel import (
    PAPER_K,
    Case,
    Defect,
    bearing_stiffness,
    cases_from_dataset,
    grid,
    load_bearing,
    load_rig,
    simulate,
    sweep,
)
from bearingmodel.analysis.measures import amplitude_measures, line_name, measures_table


def test_to_xarray_round_trips_the_case_parameters(rig):
    cases = (
        Case(
            load=300.0,
            clearance=10e-6,
            stiffness=9e9,
            speed=200.0,
            label="a",
            defects=(Defect.from_mm_deg(1.0, 20.0), Defect.from_mm_deg(0.5, 200.0, depth_um=12.0, shape="half_sine")),
        ),
        Case(
            load=424.0,
            clearance=20e-6,
            stiffness=PAPER_K,
            speed=rig.shaft_speed,
            label="b",
            defects=(
                Defect.from_mm_deg(0.8, 5.0, location="inner"),
                Defect.from_mm_deg(0.4, 90.0, location="ball", ball=4, shape="triangular"),
            ),
        ),
        Case(load=500.0, clearance=0.0, stiffness=PAPER_K, speed=rig.shaft_speed, label="healthy"),
    )
    ds = simulate(rig, cases, t_end=0.05, outputs=("x", "ay")).to_xarray()
    assert dict(ds.sizes) == {"case": 3, "time": len(ds["time"]), "defect": 2}
    assert cases_from_dataset(ds) == cases  # every field, defects included
    assert ds["x"].attrs["units"] == "m" and ds["ay"].attrs["units"] == "m/s^2"
    assert ds["load"].attrs["units"] == "N" and ds["defect_width"].attrs["units"] == "m"
    assert ds["stiffness"].attrs["units"] == "N/m^1.5" and ds["time"].attrs["units"] == "s"
    # the amplitude used is recorded beside the depth as given (None: the geometric drop)
    # um -> m: rounding
    assert math.isnan(ds["defect_depth"].values[0, 0]) and ds["defect_depth"].values[0, 1] == pytest.approx(
        12e-6, rel=1e-12, abs=0
    )
    # same value, stored
    assert ds["defect_amplitude"].values[0, 0] == pytest.approx(
        cases[0].defects[0].amplitude(rig.bearing), rel=1e-12, abs=0
    )
    assert list(ds["defect_location"].values[1]) == ["inner", "ball"]


def test_a_case_left_to_the_rig_gets_the_rigs_values(rig):
    ds = simulate(rig, Case(), t_end=0.05, outputs="x").to_xarray()
    assert ds["load"].item() == rig.load and ds["clearance"].item() == rig.bearing.clearance
    assert ds["stiffness"].item() == PAPER_K and ds["speed"].item() == rig.shaft_speed
    assert ds["n_defects"].item() == 0 and ds["defect_location"].values.tolist() == [[""]]


def test_sweep_builds_the_grid_and_selects_by_value(rig):
    K_h = bearing_stiffness(rig.bearing)
    ds = sweep(
        rig,
        t_end=0.05,
        defect=Defect.from_mm_deg(0.5, 60.0),
        healthy=True,
        load=[212.0, 424.0, 636.0],
        stiffness={"paper": PAPER_K, "hertz": K_h},
        simulate_kwargs=dict(outputs=("x",)),
    )
    assert ds.sizes["case"] == 3 * 2 * 2  # the product, and one healthy case per (load, stiffness)
    one = ds.sel(load=636.0, stiffness="hertz", defective=True)
    alone = simulate(
        rig, Case(load=636.0, stiffness=K_h, defects=(Defect.from_mm_deg(0.5, 60.0),)), t_end=0.05, outputs="x"
    )
    assert np.array_equal(one["x"].values, alone.x[0])
    assert ds.sel(load=424.0)["x"].shape[0] == 4
    assert set(ds.sel(defective=False)["n_defects"].values) == {0}
    assert ds.sel(stiffness="paper")["stiffness_value"].values.tolist() == [PAPER_K] * 6
    # units: the swept numbers keep theirs, labels carry none
    assert ds["load"].attrs["units"] == "N" and ds["stiffness_value"].attrs["units"] == "N/m^1.5"
    assert ds["stiffness"].attrs["units"] == "" and ds["defective"].attrs["units"] == ""


def test_zipped_sweep_and_its_errors(rig):
    ds = sweep(
        rig,
        t_end=0.05,
        defect=Defect.from_mm_deg(1.0, 0.0),
        zipped=True,
        position=np.radians([0.0, 30.0]),
        width=[1e-3, 0.5e-3],
        simulate_kwargs=dict(outputs=("x",)),
    )
    assert ds.sizes["case"] == 2
    assert ds["defect_width"].values[:, 0].tolist() == [1e-3, 0.5e-3]
    assert ds["position"].attrs["units"] == "rad" and ds["width"].attrs["units"] == "m"
    with pytest.raises(ValueError, match=r"zipped sweep axes must have the same length"):
        grid({"load": [1.0, 2.0], "clearance": [0.0]}, zipped=True)
    with pytest.raises(ValueError, match=r"sweep axes \['mass'\] are not allowed; allowed: \['load'"):
        sweep(rig, t_end=0.05, mass=[1.0])
    with pytest.raises(ValueError, match=r"change the defect: give a defect template"):
        sweep(rig, t_end=0.05, position=[0.0])


def test_measures_carry_si_names_units_and_the_case_coordinates(rig):
    ds = sweep(
        rig,
        t_end=1.0,
        t_discard=0.5,
        defect=Defect.from_mm_deg(1.0, 0.0),
        healthy=True,
        load=[424.0],
        simulate_kwargs=dict(outputs=("x", "ax")),
    )
    m = amplitude_measures(ds, 143.39)
    assert line_name("x", 1) == "x_bpfo_line_m" and line_name("ax", 2) == "ax_2bpfo_line_m_s2"
    assert {"x_rms_m", "x_bpfo_line_m", "x_2bpfo_line_m", "x_3bpfo_line_m", "ax_rms_m_s2"} <= set(m.data_vars)
    assert m["x_rms_m"].attrs["units"] == "m" and m["ax_rms_m_s2"].attrs["units"] == "m/s^2"
    x = ds.sel(defective=True)["x"].values[0]
    # the same std: rounding only
    assert float(m.sel(defective=True)["x_rms_m"].item()) == pytest.approx(np.std(x), rel=1e-12, abs=0)
    table = measures_table(m)
    assert {"load", "defective", "x_rms_m"} <= set(table.columns) and len(table) == 2


# ---------------------------------------------------------------------------------------------
# The user's own bearing
# ---------------------------------------------------------------------------------------------
MINIMAL = "name,ball_diameter_mm,pitch_diameter_mm,n_balls,radial_clearance_um\nMY6206,9.525,46.0,9,15\n"


def test_a_minimal_bearing_row_works_with_the_defaults(tmp_path):
    f = tmp_path / "my_bearings.csv"
    f.write_text(MINIMAL)
    b = load_bearing("MY6206", f)
    # mm -> m: rounding
    assert (b.ball_diameter, b.pitch_diameter, b.n_balls, b.clearance) == pytest.approx(
        (9.525e-3, 46e-3, 9, 15e-6), rel=1e-12, abs=0
    )
    assert b.conformity_inner == 0.52 and b.youngs_modulus == 207.5e9 and b.stiffness is None
    assert b.load_deflection_constant == bearing_stiffness(b)  # no K stated: the Hertz value
    rigs = tmp_path / "my_rigs.csv"
    rigs.write_text(
        "name,bearing,rotor_mass_kg,damping_ns_per_m,radial_load_n,shaft_speed_rpm\nmine,MY6206,6,300,800,1800\n"
    )
    rig = load_rig("mine", rigs, bearing_path=f)
    # rpm -> rad/s: rounding
    assert rig.bearing == b and rig.mass == 6.0 and rig.shaft_speed == pytest.approx(1800 * 2 * math.pi / 60, rel=1e-12)
    r = simulate(rig, Case(defects=(Defect.from_mm_deg(1.0, 0.0),)), t_end=0.05, outputs="x")
    assert np.all(np.isfinite(r.x))


@pytest.mark.parametrize(
    "row,match",
    [
        ("MY6206,9.525,46.0,9,\n", r"my_bearings.csv, row 'MY6206' \(line 2\), column 'radial_clearance_um' is empty"),
        ("MY6206,9.525,46.0,nine,15\n", r"column 'n_balls': 'nine' is not a number"),
        ("MY6206,9.525,46.0,9.5,15\n", r"column 'n_balls': '9.5' must be a whole number"),
        ("MY6206,9.525,46.0,9,15,0.4\n", r"row 'MY6206' \(line 2\): conformity_inner = 0.4 is out of range"),
    ],
)
def test_a_bad_bearing_row_is_refused_naming_the_column(tmp_path, row, match):
    header = MINIMAL.splitlines()[0] + (",conformity_inner" if row.count(",") == 5 else "")
    f = tmp_path / "my_bearings.csv"
    f.write_text(header + "\n" + row)
    with pytest.raises(ValueError, match=match) as err:
        load_bearing("MY6206", f)
    assert str(tmp_path) not in str(err.value)  # never a machine's absolute path


def test_a_table_without_a_required_column_is_refused(tmp_path):
    f = tmp_path / "b.csv"
    f.write_text("name,ball_diameter_mm,pitch_diameter_mm,n_balls\nX,8,40,9\n")
    with pytest.raises(ValueError, match=r"b.csv lacks the required column\(s\) \['radial_clearance_um'\]"):
        load_bearing("X", f)


def test_messages_name_the_packaged_table_without_a_machine_path():
    with pytest.raises(ValueError) as err:
        load_bearing("SKF9999")
    assert "bearingmodel/tables/bearings.csv" in str(err.value) and str(Path.cwd().anchor + "work") not in str(
        err.value
    )
    assert not any(part.startswith("/") for part in str(err.value).split())


# ---------------------------------------------------------------------------------------------
# The usage page's snippets (docs/usage.md) print what the page says they print
# ---------------------------------------------------------------------------------------------
README = (Path(__file__).resolve().parents[1] / "docs" / "usage.md").read_text()


def readme_section(title):
    return README.split(title, 1)[1].split("\n## ", 1)[0].split("\n### ", 1)[0]


def test_the_readme_snippet_of_locations_and_sweeps_runs_and_prints_its_number(monkeypatch, tmp_path):
    code = re.search(r"```python\n(.*?)```", readme_section("## The model beyond the paper"), re.S).group(1)
    monkeypatch.chdir(tmp_path)
    ns = {}
    exec(code, ns)
    said = float(re.search(r"select by value: ([\d.e-]+) m", code).group(1))
    got = float(ns["m"].sel(load=636.0, stiffness="hertz", defective=True).x_rms_m)
    assert got == pytest.approx(said, rel=0.005)  # the README prints three figures
    assert ns["res"].to_xarray()["defect_location"].values[:, 0].tolist() == ["outer", "inner", "ball"]


def test_the_add_your_own_bearing_recipe_prints_what_the_readme_says(monkeypatch, tmp_path):
    section = readme_section("### Add your own bearing")
    for name, body in re.findall(r"cat > (\S+) <<'CSV'\n(.*?)\nCSV", section, re.S):
        (tmp_path / name).write_text(body + "\n")
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    ns = {}
    exec(code, ns)
    f, rig = ns["f"], ns["rig"]
    bpfo, bpfi = map(float, re.search(r"BPFO ([\d.]+) Hz, BPFI ([\d.]+) Hz", code).groups())
    # independent: BPFO = Z/2 (1 - D/d_m) f_s for a zero contact angle, BPFI = Z/2 (1 + D/d_m) f_s;
    # the README prints them to 0.01 Hz: half a unit
    assert 4.5 * (1 - 9.525 / 46.0) * 30.0 == pytest.approx(bpfo, abs=0.005)
    assert 4.5 * (1 + 9.525 / 46.0) * 30.0 == pytest.approx(bpfi, abs=0.005)
    assert (round(f.bpfo, 2), round(f.bpfi, 2)) == (bpfo, bpfi)
    K = float(re.search(r"# ([\d.e]+) N/m\^1.5", code).group(1))
    assert rig.bearing.load_deflection_constant == pytest.approx(K, rel=5e-5)  # printed to 5 figures
    said = [float(v) for v in re.search(r"# ((?:[\d.e-]+ )+)m\n", code).group(1).split()]
    got = amplitude_measures(ns["ds"], f.bpfo).sel(defective=True)["x_rms_m"].values
    assert got == pytest.approx(said, rel=0.01)  # printed to two or three figures
