"""Constants the layers share: the paper's run settings and the units the data sets are given in.

SI throughout. Each says where it comes from.
"""

#: The paper's time step: 0.1 degree of cage rotation at omega_c = 100 rad/s (Section 3.1) [s].
PAPER_DT = 1.745e-5
#: Initial displacement of the rotor in X and Y (Section 3.1) [m].
PAPER_X0 = 1e-6
#: Standard gravity [m/s^2] (CGPM 1901; exact): the measured records are in g.
G = 9.80665
#: One inch [m] (exact, 1959 international yard and pound): CWRU states fault sizes in inches.
INCH = 0.0254
#: One pound-force [N] (exact: 0.45359237 kg x G): MFPT states loads in lbf.
LBF = 4.4482216152605
