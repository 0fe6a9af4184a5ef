"""The sensor models: their statistics match their parameters, the same seed gives the same
readings, and the perfect model changes nothing."""
from pathlib import Path

import numpy as np
import pytest

from sim.noise import NoisySensors, SensorModel

ENT = ["teabag", "cup"]
EE = np.array([0.5, 0.0, 0.2])
POS = {"teabag": np.array([0.45, -0.2, 0.01]), "cup": np.array([0.55, 0.0, 0.06])}


def _run(model, ticks, seed=(0,), force=0.0, load=0.0):
    s = NoisySensors(model, ENT, seed)
    return [s.read(EE, POS, {e: force for e in ENT}, {e: load for e in ENT}, {e: load for e in ENT})
            for _ in range(ticks)]


def test_motion_capture_noise_and_occlusions_match_the_parameters():
    model = SensorModel().scaled(1.0, dropout=0.1)
    out = _run(model, 20000)
    seen = np.array([pos["cup"] for _, pos in out if pos["cup"] is not None])
    hidden = np.mean([pos["cup"] is None for _, pos in out])
    assert hidden == pytest.approx(0.1, abs=0.015) and model.dropout_share() == pytest.approx(0.1)
    assert np.std(seen - POS["cup"], axis=0) == pytest.approx([model.position_std] * 3, rel=0.05)
    assert np.all(np.isnan([e["cup_distance"] for e, pos in out if pos["cup"] is None]))


def test_the_load_cell_has_its_noise_and_one_bias_per_episode():
    model = SensorModel()
    biases = []
    for seed in range(40):
        w = np.array([e["cup_weight"] for e, _ in _run(model, 400, (seed,), load=0.3)])
        assert np.std(w) == pytest.approx(model.weight_std, rel=0.15)
        biases.append(np.mean(w) - 0.3)
    assert np.std(biases) == pytest.approx(model.weight_bias_std, rel=0.35)


def test_contact_is_debounced_and_flickers_only_near_its_threshold():
    model = SensorModel()
    far = [e["cup_contact"] for e, _ in _run(model, 2000, force=model.contact_threshold + 5 * model.contact_std)]
    assert np.mean(far[model.contact_debounce:]) == 1.0 and far[0] == 0  # the debounce delays the first
    near = np.array([e["cup_contact"] for e, _ in _run(model, 2000, force=model.contact_threshold)])
    changes = np.count_nonzero(np.diff(near))
    assert 0 < changes < 0.5 * len(near)  # flicker, but no change shorter than the debounce
    runs = np.diff(np.flatnonzero(np.diff(near)))
    assert runs.min() >= model.contact_debounce


def test_latency_delays_every_reading():
    model = SensorModel.perfect().scaled(latency=3)
    s = NoisySensors(model, ENT, (0,))
    got = [s.read(EE, {e: POS[e] + k for e in ENT}, {}, {e: 0.0 for e in ENT}, {e: 0.0 for e in ENT})[1]["cup"][0]
           for k in range(8)]
    assert got[3:] == pytest.approx([POS["cup"][0] + k for k in range(5)])


def test_the_same_seed_gives_the_same_readings():
    a, b, c = (_run(SensorModel(), 50, seed) for seed in ((1, 2), (1, 2), (1, 3)))
    assert repr([x[0] for x in a]) == repr([x[0] for x in b])  # repr: NaN == NaN
    assert repr([x[0] for x in a]) != repr([x[0] for x in c])


def test_settings_round_trip_and_bad_ones_are_named():
    m = SensorModel().scaled(2.0, 0.1, 2)
    assert SensorModel.from_dict(m.as_dict()) == m
    assert SensorModel.from_dict(None).is_perfect
    with pytest.raises(ValueError, match="unknown sensor settings"):
        SensorModel.from_dict({"posiion_std": 0.001})
    with pytest.raises(ValueError, match="position_std"):
        SensorModel.from_dict({"position_std": -1})


def test_scenario_files_say_the_sensor_conditions(tmp_path):
    from modelio import ModelFileError
    from sim.scenario import load_scenario

    text = (Path(__file__).resolve().parents[2] / "sim" / "scenarios" / "nominal.yaml").read_text()
    good = tmp_path / "s.yaml"
    good.write_text(text + "sensors: {noise: 2.0, dropout: 0.1, latency: 2}\n")
    sc = load_scenario(good)
    base = SensorModel()
    m = sc.sensor_model(base)
    assert m.position_std == pytest.approx(2 * base.position_std) and m.latency == 2
    assert m.dropout_share() == pytest.approx(0.1)
    assert sc.sensor_model(SensorModel.perfect()).position_std == pytest.approx(2 * base.position_std)
    plain = load_scenario(Path(__file__).resolve().parents[2] / "sim" / "scenarios" / "nominal.yaml")
    assert plain.sensor_model(None).is_perfect and plain.sensor_model(base) == base
    for bad, field in (("sensors: {nosie: 2.0}", "nosie"), ("sensors: {dropout: 1.5}", "dropout"),
                       ("sensors: {latency: -1}", "latency"), ("sensors: 3", "sensors")):
        path = tmp_path / "bad.yaml"
        path.write_text(text + bad + "\n")
        with pytest.raises(ModelFileError, match=field):
            load_scenario(path)


def test_hidden_markers_are_filled_like_a_motion_capture_session():
    from sim.recording import columns, fill_gaps

    names = [c["name"] for c in columns()]
    col = {n: k for k, n in enumerate(names)}
    data = np.zeros((6, len(names)))
    data[:, col["ee_x"]] = 1.0
    data[:, col["cup_x"]] = np.arange(6) * 0.1
    data[:, col["cup_distance"]] = np.abs(1.0 - data[:, col["cup_x"]])
    data[2:4, [col["cup_x"], col["cup_y"], col["cup_z"], col["cup_distance"]]] = np.nan
    assert fill_gaps(data, names) == 2
    assert data[:, col["cup_x"]] == pytest.approx(np.arange(6) * 0.1)
    assert data[:, col["cup_distance"]] == pytest.approx(1.0 - np.arange(6) * 0.1)


def test_a_demo_with_a_bad_sensor_model_is_refused_naming_the_field(tmp_path):
    from modelio import ModelFileError
    from sim.demo_format import Demo, load_demo, save_demo
    from sim.recording import columns

    cols = columns()
    data = np.zeros((3, len(cols)))
    data[:, 0] = [0.0, 0.04, 0.08]
    path = save_demo(tmp_path, Demo("d", data, cols, {"rate_hz": 25, "sensors": SensorModel().as_dict()}))
    assert SensorModel.from_dict(load_demo(path).meta["sensors"]) == SensorModel()
    path.write_text(path.read_text().replace("position_std: 0.001", "position_std: -2"))
    with pytest.raises(ModelFileError, match="sensors"):
        load_demo(path)
