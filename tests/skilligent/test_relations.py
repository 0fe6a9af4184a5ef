import numpy as np
import pytest

from skilligent.relations import (distance, entity_pairs, horizontal_distance, named_relations, pair_name, pair_values,
                                  relation_set)


def test_every_pair_once_in_the_entities_order():
    assert entity_pairs(["a", "b", "c"]) == [("a", "b"), ("a", "c"), ("b", "c")]
    assert pair_name("teabag", "cup") == "teabag_cup_distance"
    assert pair_name("teabag", "cup", "horizontal") == "teabag_cup_horizontal_distance"


def test_distances_from_positions_and_tracks():
    positions = {"a": np.array([0.0, 0.0, 0.0]), "b": np.array([0.3, 0.4, 0.0]), "c": None}
    named = named_relations([("a", "b"), ("a", "c")], ["distance"])
    assert pair_values(positions, named) == {"a_b_distance": 0.5}  # c unknown: missing
    tracks = {"a": np.zeros((3, 3)), "b": np.array([[1.0, 0, 0], [0, 2.0, 0], [0, 0, 3.0]])}
    assert distance(tracks["a"], tracks["b"]).tolist() == [1.0, 2.0, 3.0]


def test_the_horizontal_distance_tells_above_from_beside():
    cup = np.array([0.5, 0.0, 0.06])
    above = cup + [0.0, 0.0, 0.10]          # held straight over the cup
    beside = cup + [0.0, -0.076, 0.065]     # a knocked teabag lifted beside it, a little lower
    # One scalar distance reads them alike (10 cm against 10 cm) ...
    assert distance(above, cup) == pytest.approx(distance(beside, cup), abs=0.001)
    # ... the horizontal one does not.
    assert horizontal_distance(above, cup) == pytest.approx(0.0)
    assert horizontal_distance(beside, cup) == pytest.approx(0.076)
    values = pair_values({"teabag": beside, "cup": cup}, named_relations([("teabag", "cup")], ["distance", "horizontal"]))
    assert values == pytest.approx({"teabag_cup_distance": 0.1, "teabag_cup_horizontal_distance": 0.076}, abs=0.001)


def test_the_relations_are_checked_and_ordered():
    assert relation_set(["horizontal", "distance"]) == ("distance", "horizontal")
    with pytest.raises(ValueError, match="unknown relations"):
        relation_set(["distance", "vertical"])
    with pytest.raises(ValueError, match="must include 'distance'"):
        relation_set(["horizontal"])
