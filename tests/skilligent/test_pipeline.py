import numpy as np
import pytest

from sim.placements import make_placements
from sim.recording import record_demo
from skilligent.pipeline import WeightLevels, entity_variables, learn_models, weight_levels


@pytest.fixture(scope="module")
def two_demos():
    placement = make_placements(1, seed=5)[0]
    return [record_demo(f"d{k}", placement, seed=20 + k)[0] for k in range(2)]


def test_learn_models_end_to_end(two_demos):
    models = learn_models(two_demos)
    recorded = [c["name"] for c in two_demos[0].columns if c.get("entity")]
    # Every pair's distance, and seen from above every pair without the person's hand (an agent).
    pairs = ["teabag_cup_distance", "teabag_cup_horizontal_distance", "teabag_kettle_distance",
             "teabag_kettle_horizontal_distance", "teabag_hand_distance", "cup_kettle_distance",
             "cup_kettle_horizontal_distance", "cup_hand_distance", "kettle_hand_distance"]
    assert models.agents == ["hand"]
    assert [v.name for v in models.variables] == recorded + pairs
    assert all(v.effect == (v.name in recorded) for v in models.variables)
    assert len(models.library.primitives_) >= 10
    assert len(models.tuples) == sum(len(s) for s in models.library.segments_)
    assert 0 < len(models.learner.affordances_) <= len(models.learner.clustering_.patterns_)
    assert all(len(s) <= len(segs) for s, segs in zip(models.sequences, models.library.segments_))
    names = {p.name for p in models.library.primitives_}
    options = {f"{a.name}/{act}" for a in models.learner.affordances_ for act in a.actions}
    assert set(models.skills) == names | options
    assert all(models.skills[k].primitive == k.split("/")[-1] for k in options)


def test_weight_levels_from_the_data():
    rng = np.random.default_rng(0)
    readings = np.concatenate([np.zeros(200), 0.6 + rng.normal(0, 0.005, 100), 0.35 + rng.normal(0, 0.005, 100)])
    levels = weight_levels(readings)
    assert levels.states == (0, 1, 2)
    assert levels(np.array([0.0, 0.34, 0.61])).tolist() == [0.0, 1.0, 2.0]
    assert WeightLevels([0.005]).states == (0, 1)


def test_variables_come_from_the_files(two_demos):
    variables, _, levels = entity_variables(two_demos)
    kinds = {v.name: v.kind for v in variables}
    assert kinds["teabag_distance"] == "continuous" and kinds["teabag_contact"] == "discrete"
    assert kinds["kettle_weight"] == "discrete" and "kettle_weight" in levels


def test_learn_writes_a_model_folder(tmp_path, two_demos, capsys):
    import yaml

    from affordance.files import load_affordance
    from graphs.files import read_graphml
    from motion.library_file import load_library
    from sim.demo_format import save_demo
    from skilligent.cli import main

    for d in two_demos:
        save_demo(tmp_path / "demos", d)
    assert main(["learn", str(tmp_path / "demos"), "--out", str(tmp_path / "models")]) == 0
    stages = [line for line in capsys.readouterr().err.splitlines() if line.startswith("[")]
    assert len(stages) == 3 and "segmenting 2 demonstrations" in stages[0]  # learning says what it is doing
    manifest = yaml.safe_load((tmp_path / "models" / "manifest.yaml").read_text())
    assert manifest["format"] == "skilligent.models/1" and manifest["demos"]["count"] == 2
    assert len(manifest["demos"]["sha256"]) == 64
    for rel in manifest["files"]["affordances"]:
        load_affordance(tmp_path / "models" / rel)
    graph = read_graphml(tmp_path / "models" / "graph.graphml")
    names = {p.split("/")[-1][: -len(".yaml")] for p in manifest["files"]["affordances"]}
    assert graph.number_of_nodes() > 0 and {n.split("/")[0] for n in graph.nodes} <= names
    assert all(graph.nodes[n]["primitive"] == n.split("/")[1] for n in graph.nodes)
    assert graph.graph["nominal"] == manifest["summary"]["nominal_sequence"]
    assert len(load_library(tmp_path / "models" / "library").primitives_) == manifest["summary"]["primitives"]


def test_learning_into_an_existing_folder_replaces_it_whole(tmp_path, two_demos):
    """No stale file of the earlier models survives; an interrupted write leaves them as they were."""
    from unittest import mock

    from skilligent import model_folder
    from skilligent.pipeline import learn_models

    out = tmp_path / "models"
    (out / "affordances").mkdir(parents=True)
    (out / "affordances" / "aff99.yaml").write_text("stale")
    (out / "manifest.yaml").write_text("old")
    models = learn_models(two_demos)
    with mock.patch.object(model_folder, "save_skills", side_effect=KeyboardInterrupt):
        with pytest.raises(KeyboardInterrupt):
            model_folder.write_model_folder(out, models, two_demos, 0)
    assert (out / "manifest.yaml").read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["models"]
    model_folder.write_model_folder(out, models, two_demos, 0)
    assert not (out / "affordances" / "aff99.yaml").exists() and [p.name for p in tmp_path.iterdir()] == ["models"]
    assert oct(out.stat().st_mode & 0o777) != oct(0o700)
    model_folder.load_model_folder(out)


def test_model_folder_loads_back_and_is_cross_checked(tmp_path, two_demos):
    import networkx as nx
    import pytest

    from graphs.files import write_graphml
    from modelio import ModelFileError
    from skilligent.model_folder import load_model_folder, write_model_folder

    models = learn_models(two_demos)
    write_model_folder(tmp_path, models, two_demos, seed=0)
    folder = load_model_folder(tmp_path)
    assert len(folder.affordances) == len(models.learner.affordances_)
    assert set(folder.graph.nodes) <= {f"{a.name}/{act}" for a in folder.affordances for act in a.actions}
    assert len(folder.library.primitives_) == len(models.library.primitives_)
    # The calibration map, fitted out of fold on the demos, comes back as written.
    assert folder.calibration.pairs_ == models.calibration.pairs_
    assert np.array_equal(folder.calibration.knots_, models.calibration.knots_)
    broken = nx.DiGraph(folder.graph)
    broken.add_edge("aff_missing", next(iter(broken.nodes)), weight=1.0, count=1)
    write_graphml(tmp_path / "graph.graphml", broken)
    with pytest.raises(ModelFileError, match="no affordance or option"):
        load_model_folder(tmp_path)


def test_the_models_carry_the_physics_of_their_demos(tmp_path, two_demos):
    import dataclasses

    import yaml

    from modelio import ModelFileError
    from skilligent.model_folder import load_model_folder, write_model_folder
    from skilligent.pipeline import demos_physics

    assert demos_physics(two_demos) == {"coupled_fingers": False, "box_finger_pads": False}
    coupled = dataclasses.replace(two_demos[1], meta={**two_demos[1].meta, "world": {"coupled_fingers": True}})
    with pytest.raises(ValueError, match="different physics settings"):
        demos_physics([two_demos[0], coupled])
    write_model_folder(tmp_path, learn_models(two_demos), two_demos, seed=0)
    assert load_model_folder(tmp_path).physics == {"coupled_fingers": False, "box_finger_pads": False}
    manifest = tmp_path / "manifest.yaml"
    data = yaml.safe_load(manifest.read_text())
    data["world"] = {"coupled_fingers": "sometimes"}
    manifest.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(ModelFileError) as info:
        load_model_folder(tmp_path)
    assert info.value.field == "world" and "manifest.yaml" in str(info.value)


def test_a_noisy_load_cell_resolves_no_load_within_its_noise():
    """With nothing held the readings are the sensor's noise; no level is learned inside it, and
    with perfect readings the resolution is the sensor's own."""
    from skilligent.pipeline import WEIGHT_RESOLUTION_KG, load_resolution, weight_levels

    rng = np.random.default_rng(0)
    t = [np.arange(100) / 25.0 for _ in range(20)]
    series = []
    for ti in t:
        x = rng.normal(0.0, 0.008, len(ti))
        x[50:80] += 0.3  # a 300 g load held for a while
        series.append(x)
    r = load_resolution(series, t)
    assert r == pytest.approx(3 * 0.008, rel=0.2)
    empty = np.concatenate([x[:50] for x in series])
    levels = weight_levels(np.concatenate(series), resolution=r)
    assert np.mean(levels(empty) == 0) > 0.99 and np.all(levels(np.full(5, 0.3)) > 0)
    naive = weight_levels(np.concatenate(series))  # the sensor's own resolution: the noise becomes a level
    assert np.mean(naive(empty) == 0) < 0.9
    assert load_resolution([np.zeros(100)] * 3, t[:3]) == WEIGHT_RESOLUTION_KG


def test_the_horizontal_relations_are_variables_unless_left_out(two_demos, tmp_path):
    from skilligent.agent import Agent
    from skilligent.model_folder import load_model_folder, write_model_folder
    from skilligent.pipeline import entity_values, variable_series
    from skilligent.relations import horizontal_distance, pair_name
    from skilligent.skills import tracked_positions

    recorded = [c["name"] for c in two_demos[0].columns if c.get("entity")]
    pairs = [("teabag", "cup"), ("teabag", "kettle"), ("teabag", "hand"), ("cup", "kettle"), ("cup", "hand"),
             ("kettle", "hand")]
    variables, _, levels = entity_variables(two_demos, relations=("distance", "horizontal"))
    names = [v.name for v in variables]
    assert names == recorded + [pair_name(a, b, r) for a, b in pairs for r in ("distance", "horizontal")]
    assert all(v.effect == (v.name in recorded) for v in variables)  # relations are context
    # The person's hand moves of its own accord: its relations seen from above are left out.
    mine, _, _ = entity_variables(two_demos, relations=("distance", "horizontal"), agents=("hand",))
    assert [v.name for v in mine] == recorded + [
        n for a, b in pairs for n in ([pair_name(a, b)] + ([] if "hand" in (a, b) else [pair_name(a, b, "horizontal")]))]
    # Each is computed from the tracked positions, seen from above.
    d = two_demos[0]
    expected = horizontal_distance(tracked_positions(d, "teabag"), tracked_positions(d, "cup"))
    assert np.allclose(variable_series(d, "teabag_cup_horizontal_distance"), expected)
    values = entity_values(d, variables, levels)
    assert np.allclose(values[:, names.index("teabag_cup_horizontal_distance")], expected)
    # Left out, only the 3-D distances stay.
    flat, _, _ = entity_variables(two_demos, relations=("distance",))
    assert [v.name for v in flat] == recorded + [pair_name(a, b) for a, b in pairs]
    # Models learned with them (the default) are read by the agent, which senses them live.
    models = learn_models(two_demos)
    write_model_folder(tmp_path / "m", models, two_demos, 0)
    folder = load_model_folder(tmp_path / "m")
    agent = Agent(folder, ik=lambda *a: np.zeros(7))
    positions = {"teabag": np.array([0.5, -0.076, 0.125]), "cup": np.array([0.5, 0.0, 0.06]),
                 "kettle": np.array([0.3, 0.2, 0.1]), "hand": np.array([0.2, -0.3, 0.1])}
    ev = agent.sense({n: 0.0 for n in recorded}, positions)
    assert ev["teabag_cup_horizontal_distance"] == pytest.approx(0.076)
    assert ev["teabag_cup_distance"] == pytest.approx(np.hypot(0.076, 0.065))
