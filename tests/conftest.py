import pytest

from bearingmodel import load_rig


@pytest.fixture(scope="session")
def rig():
    """The paper's Table 1: SKF 6205 on a 4 kg rotor, 200 N s/m, 424 N, 2400 rpm."""
    return load_rig("kulkarni2014")


@pytest.fixture(scope="session")
def bearing(rig):
    return rig.bearing
