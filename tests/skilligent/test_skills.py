import numpy as np
import pytest
import yaml

from modelio import ModelFileError
from motion.goal_frames import GoalFrame
from sim.demo_format import Demo
from skilligent.skills import EE, EE_ORN, JOINTS, Skill, learn_skills, load_skills, mean_quaternion, save_skills


def _skill():
    return Skill("m00", GoalFrame("teabag", np.array([0.0, 0.0, 0.02]), 0.003, {"world": 0.05, "teabag": 0.003}),
                 np.array([1.0, 0.0, 0.0, 0.0]), 0.08, np.linspace(-1, 1, 7), 1.6, 50)


def test_round_trip(tmp_path):
    save_skills(tmp_path / "s.yaml", {"m00": _skill(), "aff01/m00": _skill()})
    back = load_skills(tmp_path / "s.yaml", frames=["world", "start", "teabag"])
    assert set(back) == {"m00", "aff01/m00"} and back["aff01/m00"].primitive == "m00"
    assert back["m00"].goal.frame == "teabag" and np.allclose(back["m00"].goal.offset, [0, 0, 0.02])
    assert np.allclose(back["m00"].rest, np.linspace(-1, 1, 7), atol=1e-6)


@pytest.mark.parametrize("field, value, message", [
    ("frame", "kitchen", "must be one of"), ("orientation", [0.0, 0.0, 0.0, 0.1], "unit quaternion"),
    ("duration", -1.0, "positive"), ("rest", [0.0] * 6, "shape"),
])
def test_bad_fields_name_the_file_and_field(tmp_path, field, value, message):
    save_skills(tmp_path / "s.yaml", {"m00": _skill()})
    data = yaml.safe_load((tmp_path / "s.yaml").read_text())
    data["skills"]["m00"][field] = value
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError, match=message) as err:
        load_skills(tmp_path / "s.yaml", frames=["world", "start", "teabag"])
    assert "s.yaml" in str(err.value) and f"skills.m00.{field}" in str(err.value)


def test_mean_quaternion_treats_q_and_minus_q_as_one():
    q = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 0.1, 0.995]])
    m = mean_quaternion(q)
    assert np.isclose(np.linalg.norm(m), 1.0) and abs(m[3]) > 0.99


def _carry_demo(k: int, sits: float) -> Demo:
    """A demo of 20 samples: the hand lowers a kettle that hangs ``sits`` m below the grasp point,
    touching it in the first 15 samples only; the kettle moves with the hand."""
    n = 20
    ee = np.column_stack([np.full(n, 0.5), np.full(n, 0.1 * k), np.linspace(0.3, 0.2, n)])
    kettle = ee - [0.0, 0.0, sits]
    contact = (np.arange(n) < 15).astype(float)
    names = ["t", *JOINTS, "gripper_command", *EE, *EE_ORN, "kettle_contact", "kettle_x", "kettle_y", "kettle_z"]
    data = np.column_stack([np.arange(n) / 25, np.zeros((n, 7)), np.zeros(n), ee, np.tile([1.0, 0, 0, 0], (n, 1)),
                            contact, kettle])
    cols = [{"name": c, "unit": "1", "kind": "continuous"} for c in names]
    for c in cols[-3:]:
        c["tracked"] = "kettle"
    return Demo(f"d{k}", data, cols)


def test_a_skill_holds_what_the_fingers_touched_as_most_of_its_instances_began():
    demos = [_carry_demo(k, sits) for k, sits in enumerate([0.03, 0.031, 0.029])]
    skills = learn_skills(demos, {"lower": [(k, 0, 10) for k in range(3)], "after": [(k, 16, 19) for k in range(3)],
                                  "mixed": [(0, 0, 10), (1, 16, 19), (2, 16, 19)]})
    assert np.allclose(skills["lower"].holds["kettle"], [0.0, 0.0, 0.03], atol=1e-9)  # the median offset
    assert skills["after"].holds == {} and skills["mixed"].holds == {}  # not touched at most starts


def test_holds_round_trip_and_name_only_tracked_entities(tmp_path):
    s = _skill()
    s.holds = {"teabag": np.array([0.0, 0.001, 0.02])}
    save_skills(tmp_path / "s.yaml", {"m00": s})
    back = load_skills(tmp_path / "s.yaml", frames=["world", "start", "teabag"])
    assert np.allclose(back["m00"].holds["teabag"], [0.0, 0.001, 0.02])
    for bad, message in (({"world": [0, 0, 0]}, "not a tracked entity"), ({"teabag": [0, 0]}, "shape")):
        data = yaml.safe_load((tmp_path / "s.yaml").read_text())
        data["skills"]["m00"]["holds"] = bad
        (tmp_path / "s.yaml").write_text(yaml.safe_dump(data))
        with pytest.raises(ModelFileError, match=message) as err:
            load_skills(tmp_path / "s.yaml", frames=["world", "start", "teabag"])
        assert "s.yaml" in str(err.value) and "skills.m00.holds" in str(err.value)


def _reach_demo(k: int, cup: tuple[float, float], goal: tuple[float, float]) -> Demo:
    """A demo of 20 samples: the hand moves from (0.4, 0, 0.3) to (x, y) = ``goal``, 10 cm up,
    over a cup standing at ``cup`` (x, y)."""
    n = 20
    goal = np.array([*goal, 0.1])
    ee = np.linspace([0.4, 0.0, 0.3], goal, n)
    names = ["t", *JOINTS, "gripper_command", *EE, *EE_ORN, "cup_x", "cup_y", "cup_z"]
    data = np.column_stack([np.arange(n) / 25, np.zeros((n, 7)), np.zeros(n), ee, np.tile([1.0, 0, 0, 0], (n, 1)),
                            np.tile([*cup, 0.0], (n, 1))])
    cols = [{"name": c, "unit": "1", "kind": "continuous"} for c in names]
    for c in cols[-3:]:
        c["tracked"] = "cup"
    return Demo(f"d{k}", data, cols)


def test_an_option_of_few_instances_keeps_its_primitives_frame():
    # Six reaches to cups anywhere; the option holds the three whose cups stood a millimetre apart,
    # which alone would read as a goal fixed in the room.
    # The hand ends within 2.5 mm of the cup's centre; the last three all at (0.55, 0).
    cups = [(0.5, 0.1), (0.6, -0.1), (0.45, 0.2), (0.551, 0.0), (0.5495, 0.0008), (0.5498, -0.0012)]
    ends = [(0.502, 0.1), (0.6, -0.098), (0.4485, 0.2015), (0.55, 0.0), (0.55, 0.0), (0.55, 0.0)]
    demos = [_reach_demo(k, c, e) for k, (c, e) in enumerate(zip(cups, ends))]
    every = [(k, 0, 19) for k in range(6)]
    few = every[3:]
    alone = learn_skills(demos, {"aff01/reach": few}, {"aff01/reach": "reach"})
    assert alone["aff01/reach"].goal.frame == "world"
    skills = learn_skills(demos, {"reach": every, "aff01/reach": few}, {"aff01/reach": "reach"})
    assert skills["reach"].goal.frame == "cup"
    option = skills["aff01/reach"].goal
    assert option.frame == "cup" and np.allclose(option.offset, [0, 0, 0.1], atol=0.002)
    assert list(skills) == ["reach", "aff01/reach"]
