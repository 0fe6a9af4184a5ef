import numpy as np
import pytest
import yaml

from modelio import ModelFileError
from motion.dmp import DMP
from motion.dmp_file import dmp_to_dict, load_dmp, load_dmp_with_meta, save_dmp


def fitted():
    t = np.linspace(0, 1.2, 31)
    X = np.stack([np.sin(t), np.cos(2 * t), t**2], axis=1)
    return DMP().fit(t, X)


def test_round_trip_is_exact(tmp_path):
    dmp = fitted()
    path = tmp_path / "reach.yaml"
    save_dmp(path, dmp, name="reach", dimensions=["a", "b", "c"], segment={"demo": "d0", "start_index": 3})
    back, meta = load_dmp_with_meta(path)
    for attr in ("weights_", "centers_", "widths_", "start_", "goal_"):
        assert np.array_equal(getattr(back, attr), getattr(dmp, attr))
    assert back.tau_ == dmp.tau_ and back.fit_method == dmp.fit_method
    assert meta == {"name": "reach", "dimensions": ["a", "b", "c"], "segment": {"demo": "d0", "start_index": 3}}
    assert np.array_equal(back.rollout(0.01)[1], dmp.rollout(0.01)[1])


def test_an_upright_path_round_trips_and_a_file_naming_it_for_other_dimensions_is_refused(tmp_path):
    t = np.linspace(0, 1.2, 31)
    path = tmp_path / "carry.path.yaml"
    save_dmp(path, DMP(goal_scaling="upright").fit(t, np.stack([t, np.sin(t), -t], axis=1)))
    assert load_dmp(path).goal_scaling == "upright"
    data = dmp_to_dict(fitted())
    data["parameters"]["goal_scaling"] = "upright"
    data["learned"]["weights"] = [row[:] for row in data["learned"]["weights"][:2]]
    data["learned"]["start"], data["learned"]["goal"] = data["learned"]["start"][:2], data["learned"]["goal"][:2]
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError, match=r"carry\.path\.yaml.*parameters\.goal_scaling"):
        load_dmp(path)


def test_json_round_trip(tmp_path):
    dmp = fitted()
    save_dmp(tmp_path / "reach.json", dmp)
    assert np.array_equal(load_dmp(tmp_path / "reach.json").weights_, dmp.weights_)


def test_file_is_readable_and_editing_it_changes_behaviour(tmp_path):
    path = tmp_path / "reach.yaml"
    save_dmp(path, fitted())
    data = yaml.safe_load(path.read_text())
    assert data["format"] == "skilligent.dmp/1"
    data["learned"]["goal"] = [0.0, 0.0, 0.0]
    path.write_text(yaml.safe_dump(data))
    _, x, _ = load_dmp(path).rollout(0.01, duration=3.0)
    assert np.abs(x[-1]).max() < 1e-3


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda d: d["learned"].pop("weights"), "learned.weights"),
        (lambda d: d["learned"].__setitem__("centers", [0.1, 0.2]), "learned.centers"),
        (lambda d: d["learned"].__setitem__("tau", -1.0), "learned.tau"),
        (lambda d: d["learned"]["start"].__setitem__(0, "x"), "learned.start"),
        (lambda d: d["parameters"].__setitem__("fit_method", "magic"), "parameters.fit_method"),
        (lambda d: d.__setitem__("format", "other/1"), "format"),
        (lambda d: d["learned"]["widths"].__setitem__(0, -1.0), "learned.widths"),
        (lambda d: d["learned"]["goal"].__setitem__(0, float("nan")), "learned.goal"),
    ],
)
def test_malformed_file_names_file_and_field(tmp_path, edit, field):
    data = dmp_to_dict(fitted())
    edit(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError) as info:
        load_dmp(path)
    assert info.value.field == field
    assert str(path) in str(info.value) and field in str(info.value)


def test_loading_never_runs_code(tmp_path):
    path = tmp_path / "evil.yaml"
    path.write_text("!!python/object/apply:os.system ['echo pwned']\n")
    with pytest.raises(ModelFileError, match="not valid YAML"):
        load_dmp(path)
