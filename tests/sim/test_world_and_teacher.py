import numpy as np
import pytest

from sim import bodies
from sim.recording import replay


def samples_of(truth, label):
    seg = next(s for s in truth["segments"] if s["label"] == label)
    return np.arange(seg["start"], seg["end"] + 1)


def test_demo_completes_the_task(recorded):
    _, demo, truth = recorded
    assert truth["predicates"]["complete"], truth["predicates"]
    labels = [s["label"] for s in truth["segments"]]
    assert labels[:4] == ["approach_teabag", "grasp_teabag", "deliver_teabag", "release_teabag"]
    assert len(truth["segments"]) == 14
    assert np.allclose(np.diff(demo.t), 0.04)


def test_contact_is_exactly_the_fingers_touching(recorded):
    _, demo, truth = recorded
    contact = demo.column("teabag_contact")
    assert contact[samples_of(truth, "approach_teabag")].max() == 0
    assert contact[samples_of(truth, "deliver_teabag")].min() == 1
    assert contact[samples_of(truth, "approach_kettle")].max() == 0
    assert demo.column("kettle_contact")[samples_of(truth, "tilt_kettle")].min() == 1


@pytest.mark.parametrize("entity, label, mass", [
    ("teabag", "deliver_teabag", bodies.TEABAG_MASS),
    ("kettle", "deliver_kettle", bodies.KETTLE_MASS + 0.25),
    ("cup", "deliver_cup", bodies.CUP_MASS + 0.25),
])
def test_weight_reads_the_carried_mass_after_lift_off(recorded, entity, label, mass):
    _, demo, truth = recorded
    idx = samples_of(truth, label)
    lifted = idx[len(idx) // 3: -3]  # after lift-off, before setting down
    weight = demo.column(f"{entity}_weight")[lifted]
    extra = bodies.TEABAG_MASS if entity == "cup" else 0.0  # the teabag is in the cup
    assert np.abs(weight - (mass + extra)).max() < 0.05


def test_pouring_moves_water_and_the_weight_sees_it(recorded):
    _, demo, truth = recorded
    idx = samples_of(truth, "tilt_kettle")
    w = demo.column("kettle_weight")[idx]
    assert w[0] - w[-1] > 0.2  # about 250 mL left the kettle
    assert truth["predicates"]["water_in_cup_ml"] > 200 and truth["predicates"]["spilled_ml"] < 10


def test_distance_shrinks_on_approach(recorded):
    _, demo, truth = recorded
    d = demo.column("teabag_distance")[samples_of(truth, "approach_teabag")]
    assert d[0] > 0.2 and d[-1] < 0.03


def test_replay_of_the_record_completes_the_task(recorded):
    placement, demo, _ = recorded
    assert replay(demo, placement)["complete"]


def test_same_seed_same_demo(recorded):
    from sim.recording import record_demo

    placement, demo, _ = recorded
    again, _ = record_demo("demo_test", placement, seed=11)
    assert np.array_equal(again.data, demo.data)


def test_forward_kinematics_inverts_ik_and_leaves_the_world_alone():
    from sim.placements import make_placements
    from sim.world import DOWN, TeaWorld

    with TeaWorld(make_placements(1, seed=3)[0]) as w:
        before = w.joint_positions()
        target = np.array([0.5, 0.1, 0.25])
        q = w.ik(target, DOWN)
        pos, orn = w.fk(q)
        assert np.abs(pos - target).max() < 2e-3
        assert abs(abs(float(np.dot(orn, DOWN))) - 1.0) < 1e-4
        assert np.array_equal(w.joint_positions(), before)  # the simulated arm did not move
        assert not np.allclose(w.fk(before)[0], pos)
