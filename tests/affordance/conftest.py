import numpy as np
import pytest

from affordance.learning import AffordanceLearner
from affordance.synthetic import tea_service_tuples


@pytest.fixture(scope="session")
def tea():
    tuples, config = tea_service_tuples(10, 5, seed=0)
    train = np.flatnonzero(config < 7)
    test = np.flatnonzero(config >= 7)
    learner = AffordanceLearner().fit(tuples.subset(train))
    return tuples, train, test, learner


@pytest.fixture(scope="session")
def tea_per_action(tea):
    """The same tuples learned with one precondition per action, P(Z | a)."""
    tuples, train, test, _ = tea
    return tuples, train, test, AffordanceLearner(precondition="per_action").fit(tuples.subset(train))
