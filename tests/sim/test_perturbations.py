"""The person's hand gives way: it stops short of what it must not touch and steps back from what
comes at it, instead of shoving it with the unbounded force of a kinematic body."""
import numpy as np
import pybullet as p
import pytest

from sim import perturbations
from sim.perturbations import CLEARANCE, Intervention, Phase, give_way
from sim.placements import make_placements
from sim.world import TeaWorld


@pytest.fixture
def world():
    w = TeaWorld(make_placements(1, seed=3)[0])
    yield w
    w.close()


def put_hand(world, pos):
    p.resetBasePositionAndOrientation(world.bodies["hand"], list(pos), [0, 0, 0, 1], physicsClientId=world.cid)


def gap(world, entity):
    points = p.getClosestPoints(world.bodies["hand"], world.bodies[entity], 1.0, physicsClientId=world.cid)
    return min(pt[8] for pt in points)


def test_a_move_into_an_obstacle_stops_at_the_clearance_and_keeps_its_sideways_part(world):
    cup = world.pose("cup")[0]
    put_hand(world, cup + [0.2, 0.0, 0.04])
    for _ in range(80):  # 4 mm steps straight at the cup and 0.1 mm to the side
        here = world.pose("hand")[0]
        put_hand(world, here + give_way(world, np.array([-0.004, 0.0001, 0.0]), [world.bodies["cup"]]))
    assert gap(world, "cup") == pytest.approx(CLEARANCE, abs=2e-4)
    assert world.pose("hand")[0][1] - cup[1] == pytest.approx(0.008, abs=1e-6)  # the sideways part is kept


def test_a_hand_steps_back_from_an_obstacle_that_comes_at_it(world):
    cup = world.pose("cup")[0]
    put_hand(world, cup + [0.2, 0.0, 0.04])
    kettle = world.bodies["kettle"]
    p.resetBasePositionAndOrientation(kettle, (cup + [0.2 - 0.05 - 0.05 - 0.002, 0, 0]).tolist(), [0, 0, 0, 1],
                                      physicsClientId=world.cid)  # the kettle's body 2 mm from the palm
    before = world.pose("hand")[0]
    move = give_way(world, np.zeros(3), [kettle])
    assert move[0] == pytest.approx(CLEARANCE - 0.002, abs=2e-4)  # straight back, away from the kettle
    put_hand(world, before + move)
    assert gap(world, "kettle") == pytest.approx(CLEARANCE, abs=2e-4)


def run(world, iv, seconds, watch=None):
    iv.start(world)
    for _ in range(int(seconds * world.physics_hz)):
        iv.step(world)
        p.stepSimulation(physicsClientId=world.cid)
        world.t += 1.0 / world.physics_hz
        if watch is not None:
            watch()


@pytest.mark.parametrize("gives_way", [True, False])
def test_a_path_through_the_kettle_waits_at_it_then_goes_on_or_pushes_it_at_once(world, gives_way):
    kettle = world.pose("kettle")[0]
    put_hand(world, kettle + [0.25, 0.0, 0.03])
    iv = Intervention("test", "cup", [Phase(1.0, lambda w, s: s - [0.5, 0.0, 0.0])], gives_way=gives_way)
    first_moved = []

    def watch():
        if not first_moved and np.linalg.norm(world.pose("kettle")[0][:2] - kettle[:2]) > 1e-3:
            first_moved.append(world.t)
            assert gives_way or iv._waited == 0.0

    run(world, iv, 3.0, watch)
    assert iv.done and first_moved  # the path through the kettle is gone in the end
    events = {e["event"]: e["t"] for e in iv.log}
    if gives_way:  # stopped 5 mm short of the kettle and waited there before going on
        assert events["hand pushes through"] - events["hand gives way"] == pytest.approx(perturbations.PATIENCE, abs=0.02)
        assert first_moved[0] >= events["hand pushes through"]
    else:
        assert "hand gives way" not in events and first_moved[0] < 0.6


def test_a_hand_that_waits_keeps_its_clearance(world):
    kettle = world.pose("kettle")[0]
    put_hand(world, kettle + [0.25, 0.0, 0.03])
    iv = Intervention("test", "cup", [Phase(1.0, lambda w, s: s - [0.5, 0.0, 0.0])])
    run(world, iv, 1.0)  # held up from about 0.5 s, well within its patience
    assert not iv.done and gap(world, "kettle") == pytest.approx(CLEARANCE, abs=1e-3)
    assert np.linalg.norm(world.pose("kettle")[0][:2] - kettle[:2]) < 1e-4


def test_the_arm_is_no_obstacle_while_the_person_takes_something_out_of_its_grip(world):
    iv = perturbations.snatch_teabag(world, (0.42, -0.16))
    assert [ph.at_grip for ph in iv.phases] == [True, True, True, False, False, False, False]
    grip, free = iv._obstacles(world, iv.phases[1]), iv._obstacles(world, iv.phases[3])
    assert world.robot not in grip and world.robot in free
    assert world.bodies["teabag"] not in grip + free and world.bodies["hand"] not in grip + free
    assert world.bodies["cup"] in grip and world.bodies["kettle"] in free


def test_what_the_palm_holds_keeps_clear_too_but_not_of_what_rests_in_it(world):
    cup, kettle = world.bodies["cup"], world.bodies["kettle"]
    cup_pos = world.pose("cup")[0]
    p.resetBasePositionAndOrientation(world.bodies["teabag"], (cup_pos + [0, 0, 0.03]).tolist(), [0, 0, 0, 1],
                                      physicsClientId=world.cid)
    for _ in range(240):  # the teabag settles in the cup
        p.stepSimulation(physicsClientId=world.cid)
    iv = perturbations.move_cup(world, (0.5, 0.1))
    put_hand(world, iv.phases[1].target(world, None))
    iv.start(world)
    iv._phase = 1
    iv._phase_t = iv.phases[1].duration
    iv.step(world)  # the grab
    assert iv._constraint is not None and world.bodies["teabag"] in iv._resting_on_held
    p.resetBasePositionAndOrientation(kettle, (world.pose("cup")[0] + [0.0, 0.022 + 0.004 + 0.06 + 0.003, 0]).tolist(),
                                      [0, 0, 0, 1], physicsClientId=world.cid)  # the kettle's body 3 mm from the cup
    move = give_way(world, np.array([0.0, 0.004, 0.0]), [kettle], mover=cup)
    assert move[1] == pytest.approx(-(CLEARANCE - 0.003), abs=5e-4)  # the held cup steps back from the kettle


def test_a_palm_holding_the_cup_does_not_flee_a_teabag_that_rests_in_it(world, monkeypatch):
    """What rests in the held cup moves with it: neither the palm nor the cup steps back from it
    (stepping back from a teabag on the rim, the palm lifted the cup and the teabag with it, and
    climbed away)."""
    cup_pos = world.pose("cup")[0]
    p.resetBasePositionAndOrientation(world.bodies["teabag"], (cup_pos + [0, 0, 0.03]).tolist(), [0, 0, 0, 1],
                                      physicsClientId=world.cid)
    for _ in range(240):
        p.stepSimulation(physicsClientId=world.cid)
    seen = []
    real = perturbations.give_way

    def recording(w, move, obstacles, mover=None):
        seen.append(obstacles)
        return real(w, move, obstacles, mover)

    monkeypatch.setattr(perturbations, "give_way", recording)
    iv = perturbations.move_cup(world, (0.5, 0.1))
    put_hand(world, iv.phases[1].target(world, None))
    iv.start(world)
    iv._phase, iv._phase_t = 1, iv.phases[1].duration
    iv.step(world)  # the grab
    seen.clear()
    iv.step(world)
    teabag = world.bodies["teabag"]
    assert seen and all(teabag not in obstacles for obstacles in seen)
    assert any(world.bodies["kettle"] in obstacles for obstacles in seen)


def test_a_hand_told_to_come_from_above_comes_down_onto_its_first_target(world):
    """With ``approach``, the palm reaches the place beside the cup from above instead of on the
    straight line from where it rests."""
    arrival = {}
    for name, direction in (("straight", None), ("above", [0.0, 0.0, 1.0])):
        iv = perturbations.reach_cup(world, stay=0.2)
        target = iv.phases[0].target(world, None)
        if direction is not None:
            perturbations.approach_from(iv, direction)
        seen = []
        run(world, iv, 1.6, watch=lambda: seen.append(world.pose("hand")[0]))
        seen = np.array(seen)
        at = np.flatnonzero(np.linalg.norm(seen[:, :2] - target[:2], axis=1) < 0.015)[0]
        arrival[name] = seen[at, 2] - target[2]  # the palm's height as it first gets there
        put_hand(world, world.placement.hand)
    assert arrival["above"] > perturbations.APPROACH_DISTANCE - 0.01
    assert arrival["straight"] < 0.05
