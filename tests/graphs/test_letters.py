"""Letter graphs (the paper's Fig. 9b types) expand onto options and are validated on load."""
from pathlib import Path

import pytest

from graphs.files import read_graph
from graphs.letters import letter_graph_from_dict
from modelio import ModelFileError

ROOT = Path(__file__).resolve().parents[2]
BASE = {"format": "skilligent.letter-graph/1", "name": "t", "letters": {"b": "approach", "c": "grasp", "o": "goal"},
        "mapping": {"b": ["x/1"], "c": ["y/2", "y/3"], "o": ["z/4"]}}


def test_a_sequence_chains_the_letters_options_and_none_leaves_no_edge():
    G = letter_graph_from_dict({**BASE, "sequence": ["b", "c", "o"]})
    assert list(G.edges) == [("x/1", "y/2"), ("y/2", "y/3"), ("y/3", "z/4")]
    assert G.graph["nominal"] == ["x/1", "y/2", "y/3", "z/4"]
    assert G.nodes["x/1"]["starts"] == 1 and G.nodes["z/4"]["ends"] == 1
    reordered = letter_graph_from_dict({**BASE, "sequence": ["c", "b", "o"]})
    assert ("y/3", "x/1") in reordered.edges and ("x/1", "z/4") in reordered.edges
    empty = letter_graph_from_dict({**BASE, "sequence": []})
    assert empty.number_of_edges() == 0 and empty.number_of_nodes() == 4 and empty.nodes["z/4"]["ends"] == 1


@pytest.mark.parametrize("change, field", [({"sequence": ["b", "q"]}, "sequence"), ({"goal": "q"}, "goal"),
                                           ({"mapping": {"q": ["x/1"]}}, "mapping.q"), ({"edges": []}, "edges")])
def test_a_bad_letter_graph_names_the_field(change, field):
    with pytest.raises(ModelFileError, match=field.replace(".", r"\.")):
        letter_graph_from_dict({**BASE, "sequence": ["b"], **change}, "g.yaml")


def test_the_committed_graph_types_map_onto_the_models_options():
    from skilligent.model_folder import load_model_folder

    models = load_model_folder(ROOT / "models" / "tea_service")
    own = set(models.graph.graph["nominal"])
    sizes = {}
    for t in ("type1", "type2", "type3", "type4"):
        G = models.with_graph(ROOT / "models" / "tea_service" / "graphs" / f"{t}.yaml").graph
        assert set(G.nodes) == own  # every letter maps onto options of the nominal sequence
        sizes[t] = G.number_of_edges()
    assert sizes["type4"] == 0 and sizes["type1"] == len(own) - 1
    # Type 1 is the learned nominal order itself.
    assert read_graph(ROOT / "models" / "tea_service" / "graphs" / "type1.yaml").graph["nominal"] == \
        models.graph.graph["nominal"]


def test_a_graph_naming_an_unknown_option_is_refused(tmp_path):
    import yaml

    from skilligent.model_folder import load_model_folder

    path = tmp_path / "g.yaml"
    path.write_text(yaml.safe_dump({**BASE, "sequence": ["b"]}))
    with pytest.raises(ModelFileError, match="options the models do not have"):
        load_model_folder(ROOT / "models" / "tea_service").with_graph(path)
