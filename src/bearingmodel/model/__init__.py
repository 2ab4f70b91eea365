"""The paper's model: geometry, kinematics, contact, statics, defects, dynamics and results.

* :mod:`~bearingmodel.model.bearing`: geometry, stiffness, the bearing and rig tables (paper
  Table 1);
* :mod:`~bearingmodel.model.kinematics`: Eqs. 1-3, speed profiles;
* :mod:`~bearingmodel.model.contact`: Eqs. 6a, 7a-7c, the ball-force law;
* :mod:`~bearingmodel.model.load_distribution`: Eq. 4, static equilibrium, the linearised rotor;
* :mod:`~bearingmodel.model.defects`: Eqs. 8-9; outer-race, inner-race and ball defects;
* :mod:`~bearingmodel.model.case`: one simulated case;
* :mod:`~bearingmodel.model.dynamics`: Eqs. 5b, 6b, 10-11, the compiled kernel and
  :func:`~bearingmodel.model.dynamics.simulate`;
* :mod:`~bearingmodel.model.results`: the labelled :class:`~bearingmodel.model.results.Result`,
  grids of cases;
* :mod:`~bearingmodel.model.impacts`: where a defect acts.

SI units inside; the paper's equation numbers in the docstrings.
"""
