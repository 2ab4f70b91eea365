"""Internal speeds and characteristic defect frequencies (paper Eqs. 1-3; Harris ch. 8).

Outer race fixed, inner race turning with the shaft at omega_s, no slip. With
gamma' = D cos(alpha) / d_m:

* cage, Eq. (2): omega_c = omega_s (1 - gamma') / 2
* ball spin about its own axis, Eq. (3): omega_R = omega_s d_m / (2 D) (1 - gamma'^2)

Eq. (3) of the paper writes n_s (rpm) beside an angular velocity; here every speed is rad/s and
every frequency Hz, consistently. The defect frequencies follow from the same two speeds:
FTF = omega_c / 2 pi, BPFO = Z FTF, BPFI = Z (f_s - FTF), BSF = omega_R / 2 pi.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .bearing import Bearing
from ._checks import check_positive


def _gamma(bearing: Bearing) -> float:
    return bearing.ball_diameter * math.cos(bearing.contact_angle) / bearing.pitch_diameter


def cage_speed(bearing: Bearing, shaft_speed: float) -> float:
    """Cage (ball-set) angular velocity omega_c [rad/s], Eq. (2)."""
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    return 0.5 * ws * (1.0 - _gamma(bearing))


def ball_spin_speed(bearing: Bearing, shaft_speed: float) -> float:
    """Ball angular velocity about its own axis omega_R [rad/s], Eq. (3) in consistent units."""
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    g = _gamma(bearing)
    return 0.5 * ws * bearing.pitch_diameter / bearing.ball_diameter * (1.0 - g * g)


@dataclass(frozen=True)
class DefectFrequencies:
    """Characteristic frequencies [Hz] at one shaft speed."""

    shaft: float
    ftf: float
    bpfo: float
    bpfi: float
    bsf: float

    @property
    def two_bsf(self) -> float:
        return 2.0 * self.bsf

    def orders(self) -> dict[str, float]:
        """The frequencies as multiples of the shaft frequency (CWRU publishes these)."""
        return {"FTF": self.ftf / self.shaft, "BPFO": self.bpfo / self.shaft,
                "BPFI": self.bpfi / self.shaft, "BSF": self.bsf / self.shaft,
                "2xBSF": self.two_bsf / self.shaft}


def defect_frequencies(bearing: Bearing, shaft_speed: float) -> DefectFrequencies:
    """FTF, BPFO, BPFI and BSF [Hz] for ``shaft_speed`` [rad/s]."""
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    fs = ws / (2.0 * math.pi)
    ftf = cage_speed(bearing, ws) / (2.0 * math.pi)
    Z = bearing.n_balls
    return DefectFrequencies(shaft=fs, ftf=ftf, bpfo=Z * ftf, bpfi=Z * (fs - ftf),
                             bsf=ball_spin_speed(bearing, ws) / (2.0 * math.pi))
