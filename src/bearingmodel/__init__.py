"""[Re] Kulkarni & Sahasrabudhe (2014): a 2-DOF ball-bearing model with localized defects.

The package in layers, each importing only from those below it (``make lint`` checks it):

* :mod:`bearingmodel.plotting`: figure style, spectra plots, ``save_figure``;
* :mod:`bearingmodel.analysis`: sweeps at scale, per-case features, amplitudes, chaos checks;
* :mod:`bearingmodel.diagnosis`: Smith & Randall's benchmark methods, the grading rule, ``diagnose``;
* :mod:`bearingmodel.model`: the paper's model (geometry, kinematics, contact, statics, defects,
  dynamics, results);
* :mod:`bearingmodel.measurement` (the transfer path to the accelerometer, resampling, noise),
  :mod:`bearingmodel.signal` (spectra, envelope, kurtogram: arrays and a rate in) and
  :mod:`bearingmodel.io` (the packaged tables, the measured records);
* :mod:`bearingmodel.constants` and the input checks.

The names most work needs are here at the top: a rig
(:func:`~bearingmodel.model.bearing.load_rig`), cases (:class:`~bearingmodel.model.case.Case`,
:class:`~bearingmodel.model.defects.Defect`), :func:`~bearingmodel.model.dynamics.simulate`,
:func:`~bearingmodel.analysis.sweeps.sweep`, spectra. SI units inside; the paper's equation
numbers in docstrings.
"""

from .analysis.sweeps import sweep
from .model.bearing import Bearing, Rig, bearing_names, load_bearing, load_rig, rpm_to_rad_s
from .model.contact import PAPER_K, ball_forces, bearing_stiffness, combine_stiffness, contact_geometry, race_stiffness
from .model.defects import LOCATIONS, SHAPES, Defect, geometric_depth, hermite_basis, hermite_pulse, pulse_shape
from .model.dynamics import INTEGRATORS, PAPER_DT, Case, IntegrationDiverged, simulate, stable_step
from .model.kinematics import (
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
from .model.load_distribution import (
    LinearisedRotor,
    LoadDistribution,
    linear_stiffness,
    linearised_rotor,
    static_equilibrium,
)
from .model.results import Result, cases_from_dataset, grid
from .signal.spectra import (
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
