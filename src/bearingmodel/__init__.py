"""[Re] Kulkarni & Sahasrabudhe (2014): a 2-DOF ball-bearing model with localized defects.

The model, one concern per module (SI units inside, the paper's equation numbers in docstrings):
:mod:`.bearing` (geometry, stiffness, Table 1), :mod:`.kinematics` (Eqs. 1-3, speed profiles),
:mod:`.contact` (Eqs. 6a, 7a-7c, the ball-force law), :mod:`.load_distribution` (Eq. 4, statics,
the linearised rotor), :mod:`.defects` (Eqs. 8-9; outer, inner, ball locations), :mod:`.dynamics`
(Eqs. 5b, 6b, 10-11), :mod:`.results` (labelled results, sweeps), :mod:`.spectra`,
:mod:`.measures`; :mod:`.figures` and :mod:`.paths` serve the notebooks.
"""

from .bearing import Bearing, Rig, bearing_names, load_bearing, load_rig, rpm_to_rad_s
from .contact import PAPER_K, ball_forces, bearing_stiffness, combine_stiffness, contact_geometry, race_stiffness
from .defects import LOCATIONS, SHAPES, Defect, geometric_depth, hermite_basis, hermite_pulse, pulse_shape
from .dynamics import INTEGRATORS, PAPER_DT, Case, IntegrationDiverged, simulate, stable_step
from .kinematics import (
    ConstantSpeed,
    DefectFrequencies,
    LinearRamp,
    SinusoidalSpeed,
    SpeedProfile,
    TachometerSpeed,
    ball_spin_speed,
    cage_speed,
    defect_frequencies,
)
from .load_distribution import LinearisedRotor, LoadDistribution, linear_stiffness, linearised_rotor, static_equilibrium
from .results import Result, cases_from_dataset, grid, sweep
from .spectra import (
    Line,
    Spectrum,
    amplitude_spectrum,
    envelope,
    envelope_spectrum,
    fast_length,
    find_line,
    read_line_and_sidebands,
    sidebands,
)

__all__ = [
    "Bearing",
    "Rig",
    "bearing_names",
    "load_bearing",
    "load_rig",
    "rpm_to_rad_s",
    "PAPER_K",
    "ball_forces",
    "bearing_stiffness",
    "combine_stiffness",
    "contact_geometry",
    "race_stiffness",
    "LOCATIONS",
    "SHAPES",
    "Defect",
    "geometric_depth",
    "hermite_basis",
    "hermite_pulse",
    "pulse_shape",
    "INTEGRATORS",
    "PAPER_DT",
    "Case",
    "IntegrationDiverged",
    "Result",
    "simulate",
    "stable_step",
    "ConstantSpeed",
    "DefectFrequencies",
    "LinearRamp",
    "SinusoidalSpeed",
    "SpeedProfile",
    "TachometerSpeed",
    "ball_spin_speed",
    "cage_speed",
    "defect_frequencies",
    "LinearisedRotor",
    "LoadDistribution",
    "linear_stiffness",
    "linearised_rotor",
    "static_equilibrium",
    "cases_from_dataset",
    "grid",
    "sweep",
    "Spectrum",
    "amplitude_spectrum",
    "envelope",
    "envelope_spectrum",
    "find_line",
    "fast_length",
    "sidebands",
    "read_line_and_sidebands",
    "Line",
]
