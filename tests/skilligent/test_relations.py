import numpy as np

from skilligent.relations import distance, entity_pairs, pair_distances, pair_name


def test_every_pair_once_in_the_entities_order():
    assert entity_pairs(["a", "b", "c"]) == [("a", "b"), ("a", "c"), ("b", "c")]
    assert pair_name("teabag", "cup") == "teabag_cup_distance"


def test_distances_from_positions_and_tracks():
    positions = {"a": np.array([0.0, 0.0, 0.0]), "b": np.array([0.3, 0.4, 0.0]), "c": None}
    assert pair_distances(positions, [("a", "b"), ("a", "c")]) == {"a_b_distance": 0.5}  # c unknown: missing
    tracks = {"a": np.zeros((3, 3)), "b": np.array([[1.0, 0, 0], [0, 2.0, 0], [0, 0, 3.0]])}
    assert distance(tracks["a"], tracks["b"]).tolist() == [1.0, 2.0, 3.0]
