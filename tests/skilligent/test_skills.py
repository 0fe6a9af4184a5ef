import numpy as np
import pytest
import yaml

from modelio import ModelFileError
from motion.goal_frames import GoalFrame
from skilligent.skills import Skill, load_skills, mean_quaternion, save_skills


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
