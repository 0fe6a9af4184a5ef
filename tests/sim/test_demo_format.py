import numpy as np
import pytest
import yaml

from modelio import ModelFileError
from sim.demo_format import load_demo, load_demo_folder, load_truth, save_demo


def test_round_trip(tmp_path, recorded):
    _, demo, truth = recorded
    manifest = save_demo(tmp_path, demo, truth)
    back = load_demo(manifest)
    assert np.array_equal(back.data, demo.data) and back.columns == demo.columns
    assert back.meta["placement"] == demo.meta["placement"]
    assert load_truth(tmp_path, demo.id)["segments"] == truth["segments"]
    assert [d.id for d in load_demo_folder(tmp_path)] == [demo.id]
    header = (tmp_path / f"{demo.id}.csv").read_text().splitlines()[0]
    assert header.startswith("t [s],q1 [rad]") and "teabag_weight [kg]" in header


def corrupt(tmp_path, demo, how):
    manifest = save_demo(tmp_path, demo)
    csv_path = tmp_path / f"{demo.id}.csv"
    lines = csv_path.read_text().splitlines()
    if how == "number":
        cells = lines[5].split(",")
        cells[3] = "abc"
        lines[5] = ",".join(cells)
    elif how == "nan":
        cells = lines[7].split(",")
        cells[2] = "nan"
        lines[7] = ",".join(cells)
    elif how == "short":
        lines[9] = ",".join(lines[9].split(",")[:-1])
    elif how == "header":
        lines[0] = lines[0].replace("q3 [rad]", "q3 [deg]")
    elif how == "state":
        names = [h.split(" [")[0] for h in lines[0].split(",")]
        cells = lines[4].split(",")
        cells[names.index("cup_contact")] = "2.0"
        lines[4] = ",".join(cells)
    csv_path.write_text("\n".join(lines) + "\n")
    data = yaml.safe_load(manifest.read_text())
    data.pop("sha256")  # an edited file: the checksum would (rightly) refuse it first
    manifest.write_text(yaml.safe_dump(data, sort_keys=False))
    return manifest


@pytest.mark.parametrize("how, where, words", [
    ("number", "row 6", "not a number"),
    ("nan", "row 8", "missing"),
    ("short", "row 10", "values"),
    ("header", "row 1", "q3 [rad]"),
    ("state", "row 5", "cup_contact"),
])
def test_bad_csv_names_file_row_and_column(tmp_path, recorded, how, where, words):
    manifest = corrupt(tmp_path, recorded[1], how)
    with pytest.raises(ModelFileError) as info:
        load_demo(manifest)
    assert info.value.field == where and words in str(info.value)
    assert f"{recorded[1].id}.csv" in str(info.value)


def test_checksum_catches_edits(tmp_path, recorded):
    manifest = save_demo(tmp_path, recorded[1])
    csv_path = tmp_path / f"{recorded[1].id}.csv"
    csv_path.write_text(csv_path.read_text().replace("0.04,", "0.05,", 1))
    with pytest.raises(ModelFileError, match="sha256"):
        load_demo(manifest)


def test_the_physics_settings_are_recorded_and_read_back(tmp_path, recorded):
    _, demo, _ = recorded
    assert demo.meta["world"] == {"coupled_fingers": False, "box_finger_pads": False}
    assert load_demo(save_demo(tmp_path, demo)).meta["world"] == {"coupled_fingers": False, "box_finger_pads": False}


@pytest.mark.parametrize("world, words", [
    ({"coupled_fingers": "yes"}, "true or false"),
    ({"gravity": 3.0}, "unknown physics setting"),
    ("coupled", "mapping"),
])
def test_a_bad_physics_setting_names_file_and_field(tmp_path, recorded, world, words):
    manifest = save_demo(tmp_path, recorded[1])
    data = yaml.safe_load(manifest.read_text())
    data["world"] = world
    manifest.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(ModelFileError) as info:
        load_demo(manifest)
    assert info.value.field == "world" and words in str(info.value) and manifest.name in str(info.value)
