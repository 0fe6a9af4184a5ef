import pytest

from sim.placements import make_placements
from sim.recording import record_demo


@pytest.fixture(scope="session")
def recorded():
    """One full demonstration (about 2 s of computing), shared by the sim tests."""
    placement = make_placements(1, seed=3)[0]
    demo, truth = record_demo("demo_test", placement, seed=11)
    return placement, demo, truth
