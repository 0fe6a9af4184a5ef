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


@pytest.mark.parametrize("box_finger_pads", [False, True])
def test_closed_form_kinematics_agree_with_the_simulated_arm(box_finger_pads):
    import pybullet as p

    from sim.placements import make_placements
    from sim.world import ARM_JOINTS, LOWER, UPPER, TeaWorld

    rng = np.random.default_rng(4)
    with TeaWorld(make_placements(1, seed=3)[0], box_finger_pads=box_finger_pads) as w:
        for q in rng.uniform(LOWER[:7], UPPER[:7], size=(200, 7)):
            for j, v in zip(ARM_JOINTS, q):
                p.resetJointState(w.robot, j, v, physicsClientId=w.cid)
            pos, orn = w.grasp_pose()  # pybullet's own forward kinematics of the simulated arm
            fk_pos, fk_orn = w.fk(q)
            assert np.abs(fk_pos - pos).max() < 1e-6
            assert np.abs(fk_orn - orn).max() < 1e-6  # the same quaternion, sign included


def test_quaternions_from_matrices_take_bullets_sign():
    import pybullet as p

    from sim.kinematics import matrix_to_quaternion

    rng = np.random.default_rng(1)
    for q in rng.normal(size=(300, 4)):
        q /= np.linalg.norm(q)
        m = np.array(p.getMatrixFromQuaternion(q)).reshape(3, 3)
        expected = q if q[3] >= 0 else -q
        got = matrix_to_quaternion(m)
        assert np.allclose(np.abs(got), np.abs(expected), atol=1e-9)
        assert np.isclose(abs(float(got @ q)), 1.0, atol=1e-9)


def test_a_water_first_demo_by_the_varied_teacher_serves_in_its_order():
    from sim.placements import make_placements
    from sim.recording import record_demo
    from sim.teacher import MOTIONS

    demo, truth = record_demo("w", make_placements(2, 0)[1], 11, order="water_first", style="varied")
    labels = [s["label"] for s in truth["segments"]]
    water_first = MOTIONS[4:10] + MOTIONS[:4] + MOTIONS[10:]
    # A corrected approach is two runs of one label; the order of the sub-motions is the water-first one.
    assert [lab for k, lab in enumerate(labels) if k == 0 or lab != labels[k - 1]] == list(water_first)
    assert truth["predicates"]["complete"] and truth["order"] == "water_first"
    assert "order" not in demo.meta  # ground truth: the learning never reads it


def test_a_demo_set_mixes_its_orders_by_each_demo_s_seed():
    from sim.generate import demo_order

    orders = ("teabag_first", "water_first")
    drawn = [demo_order(s, orders) for s in range(200)]
    assert 70 < drawn.count("water_first") < 130
    assert drawn == [demo_order(s, orders) for s in range(200)]  # the seed alone decides
    assert {demo_order(s, ("water_first",)) for s in range(20)} == {"water_first"}


def test_an_interrupted_demo_set_leaves_the_earlier_folder_as_it_was(tmp_path):
    import pytest

    from sim.generate import generate_demos

    out = tmp_path / "demos"
    out.mkdir()
    (out / "index.yaml").write_text("format: skilligent.demo-index/1\n")
    before = sorted(p.name for p in out.iterdir())

    def interrupt(done, total):
        raise KeyboardInterrupt  # Ctrl-C once the first demo is written

    with pytest.raises(KeyboardInterrupt):
        generate_demos(out, configs=1, per_config=2, seed=0, progress=interrupt)
    assert sorted(p.name for p in out.iterdir()) == before
    assert (out / "index.yaml").read_text() == "format: skilligent.demo-index/1\n"
    assert [p.name for p in tmp_path.iterdir()] == ["demos"]  # no temporary folder left behind
