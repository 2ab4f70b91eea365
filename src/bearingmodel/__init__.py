"""[Re] Kulkarni & Sahasrabudhe (2014): a 2-DOF ball-bearing model with outer-race defects.

The model, one concern per module (SI units inside, the paper's equation numbers in docstrings):
:mod:`.bearing` (geometry, Table 1), :mod:`.kinematics` (Eqs. 1-3), :mod:`.contact` (Eqs. 7a-7c),
:mod:`.load_distribution` (Eq. 4), :mod:`.defects` (Eqs. 8-9), :mod:`.dynamics` (Eqs. 5b, 6b,
10-11), :mod:`.spectra`; :mod:`.figures` and :mod:`.paths` serve the notebooks.
"""

from .bearing import Bearing, Rig, bearing_names, load_bearing, load_rig, rpm_to_rad_s
from .contact import PAPER_K, bearing_stiffness, combine_stiffness, contact_geometry, race_stiffness
from .defects import SHAPES, Defect, geometric_depth, hermite_basis, hermite_pulse, pulse_shape
from .dynamics import (INTEGRATORS, PAPER_DT, Case, IntegrationDiverged, Result, simulate,
                       stable_step)
from .kinematics import DefectFrequencies, ball_spin_speed, cage_speed, defect_frequencies
from .load_distribution import LoadDistribution, linear_stiffness, static_equilibrium
from .spectra import Spectrum, amplitude_spectrum, envelope, envelope_spectrum

__all__ = [
    "Bearing", "Rig", "bearing_names", "load_bearing", "load_rig", "rpm_to_rad_s",
    "PAPER_K", "bearing_stiffness", "combine_stiffness", "contact_geometry", "race_stiffness",
    "SHAPES", "Defect", "geometric_depth", "hermite_basis", "hermite_pulse", "pulse_shape",
    "INTEGRATORS", "PAPER_DT", "Case", "IntegrationDiverged", "Result", "simulate", "stable_step",
    "DefectFrequencies", "ball_spin_speed", "cage_speed", "defect_frequencies",
    "LoadDistribution", "linear_stiffness", "static_equilibrium",
    "Spectrum", "amplitude_spectrum", "envelope", "envelope_spectrum",
]
