"""The tea-service world: a Franka Panda, a table, a cup, a kettle with water, a teabag, a hand.

pybullet in DIRECT mode (``gui=True`` for people with a display). Physics at 250 Hz, so that ten
steps make one 25 Hz sample (240 Hz does not divide). Every pybullet call passes its
``physicsClientId``, so several worlds can live in one process.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pybullet as p
import pybullet_data

from sim import bodies
from sim.kinematics import ArmKinematics
from sim.noise import NoisySensors, SensorModel
from sim.robot_model import panda_urdf
from sim.sensors import SensorAccumulator
from sim.water import WaterModel

PHYSICS_HZ = 250
SAMPLE_HZ = 25
STEPS_PER_SAMPLE = PHYSICS_HZ // SAMPLE_HZ
ENTITIES = ("teabag", "cup", "kettle", "hand")
ARM_JOINTS = tuple(range(7))
FINGER_JOINTS = (9, 10)
HAND_LINK, GRASP_LINK = 8, 11
GRASP_LINK_NAME = "panda_grasptarget"  # the URDF's name of link GRASP_LINK
FINGER_LINKS = FINGER_JOINTS  # each finger joint moves the link of the same index
CARRYING_LINKS = (HAND_LINK, *FINGER_LINKS)
HOME_Q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785])
ARM_FORCES = [87.0] * 4 + [12.0] * 3
GRIP_FORCE = 40.0  # N: at 20 N the kettle turns in the grip while pouring
# IK needs joint-limit arrays with all 9 movable joints (7 arm + 2 fingers); 7 are silently ignored.
LOWER = [-2.9671, -1.8326, -2.9671, -3.0718, -2.9671, -0.0175, -2.9671, 0.0, 0.0]
UPPER = [2.9671, 1.8326, 2.9671, -0.0698, 2.9671, 3.7525, 2.9671, 0.04, 0.04]
RANGES = [u - lo for u, lo in zip(UPPER, LOWER)]
DOWN = p.getQuaternionFromEuler([np.pi, 0.0, 0.0])


@dataclass
class Placement:
    """Where the entities start (x, y on the table; the hand also has a height)."""

    teabag: tuple[float, float]
    cup: tuple[float, float]
    kettle: tuple[float, float]
    hand: tuple[float, float, float]

    def as_dict(self) -> dict:
        return {k: [float(v) for v in getattr(self, k)] for k in ENTITIES}


@dataclass
class Reading:
    """One 25 Hz sample of everything the robot records."""

    t: float
    q: np.ndarray
    gripper: float
    ee_pos: np.ndarray
    ee_orn: np.ndarray
    entities: dict[str, float] = field(default_factory=dict)
    # Motion capture: each entity's grasp point in the world frame (the paper's robot tracked them).
    positions: dict[str, np.ndarray] = field(default_factory=dict)


class TeaWorld:
    """One tea-service episode's physics.

    Parameters
    ----------
    placement : Placement
    gui : bool
        Open pybullet's GUI (needs a display); DIRECT otherwise.
    water_ml : float
        Water in the kettle at the start (1 mL weighs 1 g).
    coupled_fingers : bool
        Couple the two finger joints by a gear constraint, mirror images as in the real Panda
        hand (bullet3's panda_sim_grasp.py). Off by default: the committed demonstrations and
        models were made with independent finger motors (docs/results.md measures both).
    box_finger_pads : bool
        Fingers that collide as boxes over their pads instead of the convex hull of the finger
        mesh (:mod:`sim.robot_model`): a released kettle no longer rests on a finger's tip. Off by
        default for the same reason (docs/design.md, "Decisions": the kettle hook).
    """

    def __init__(self, placement: Placement, gui: bool = False, water_ml: float = 250.0,
                 coupled_fingers: bool = False, box_finger_pads: bool = False):
        self.cid = p.connect(p.GUI if gui else p.DIRECT)
        cid = self.cid
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=cid)
        p.setTimeStep(1.0 / PHYSICS_HZ, physicsClientId=cid)
        p.setGravity(0, 0, -9.81, physicsClientId=cid)
        self.table = p.loadURDF("plane.urdf", physicsClientId=cid)
        self.box_finger_pads = bool(box_finger_pads)
        self.robot = p.loadURDF(panda_urdf(self.box_finger_pads), [0, 0, 0], useFixedBase=True, physicsClientId=cid)
        self._kinematics: ArmKinematics | None = None  # made on first use
        for link in FINGER_JOINTS:
            p.changeDynamics(self.robot, link, lateralFriction=1.2, spinningFriction=0.002, physicsClientId=cid)
        for j, q in zip(ARM_JOINTS, HOME_Q):
            p.resetJointState(self.robot, j, q, physicsClientId=cid)
        for j in FINGER_JOINTS:
            p.resetJointState(self.robot, j, 0.04, physicsClientId=cid)
        self.coupled_fingers = bool(coupled_fingers)
        if self.coupled_fingers:
            # Independent finger motors let one finger close to its stop while the other yields:
            # a grasped bar slides off centre while carried and, put down, leans on a finger.
            gear = p.createConstraint(self.robot, FINGER_JOINTS[0], self.robot, FINGER_JOINTS[1], p.JOINT_GEAR,
                                      [1, 0, 0], [0, 0, 0], [0, 0, 0], physicsClientId=cid)
            p.changeConstraint(gear, gearRatio=-1, erp=0.1, maxForce=50, physicsClientId=cid)
        self.placement = placement
        self.bodies = {
            "teabag": bodies.make_teabag(cid, (*placement.teabag, 0.0)).uid,
            "cup": bodies.make_cup(cid, (*placement.cup, 0.0)).uid,
            "kettle": bodies.make_kettle(cid, (*placement.kettle, 0.0)).uid,
            "hand": bodies.make_hand(cid, placement.hand).uid,
        }
        self.water = WaterModel(kettle_ml=water_ml)
        self._set_kettle_mass()
        self.physics_hz = PHYSICS_HZ
        self.sensors = SensorAccumulator(self, CARRYING_LINKS, GRASP_LINK, FINGER_LINKS)
        self.noisy: NoisySensors | None = None  # perfect sensors until use_sensors (sim.noise)
        self.t = 0.0
        self._q_prev = HOME_Q.copy()
        self._q_target = HOME_Q.copy()
        self._finger_target = 0.04
        self.step_hooks = []  # callables(world) run every physics step (perturbations)
        self.sample_hooks = []  # callables(world) run every sample
        for _ in range(50):  # let everything settle on the table
            self._physics_step(1.0)

    # ------------------------------------------------------------------ control
    def ik(self, pos, orn=DOWN, rest=None) -> np.ndarray:
        """Joint angles (7,) that put the grasp point at ``pos`` with orientation ``orn``."""
        # The null space pulls towards a comfortable, elbow-bent posture; pulling towards the current
        # joints instead lets the elbow drift into its limit when the arm reaches far.
        rest = list(HOME_Q if rest is None else rest) + [0.04, 0.04]
        sol = p.calculateInverseKinematics(self.robot, GRASP_LINK, list(pos), list(orn), lowerLimits=LOWER,
                                           upperLimits=UPPER, jointRanges=RANGES, restPoses=rest,
                                           maxNumIterations=100, residualThreshold=1e-5, physicsClientId=self.cid)
        return np.array(sol[:7])

    def fk(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Grasp-point position (3,) and orientation (4,) of the arm at joints ``q`` (7,), wherever
        the simulated arm is now (closed-form kinematics from the URDF answer)."""
        if self._kinematics is None:
            self._kinematics = ArmKinematics(panda_urdf(self.box_finger_pads), GRASP_LINK_NAME)
        return self._kinematics.pose(q)

    def command(self, q: np.ndarray, gripper: float | None = None) -> None:
        """Arm joint targets for the next sample (interpolated over its physics steps) and the
        finger target per finger in metres (0.04 open, 0 closed with 40 N)."""
        self._q_prev = self._q_target
        self._q_target = np.asarray(q, dtype=float)
        if gripper is not None:
            self._finger_target = float(gripper)

    def _physics_step(self, alpha: float) -> None:
        cid = self.cid
        q = self._q_prev + alpha * (self._q_target - self._q_prev)
        p.setJointMotorControlArray(self.robot, ARM_JOINTS, p.POSITION_CONTROL, targetPositions=list(q),
                                    forces=ARM_FORCES, physicsClientId=cid)
        p.setJointMotorControlArray(self.robot, FINGER_JOINTS, p.POSITION_CONTROL,
                                    targetPositions=[self._finger_target] * 2, forces=[GRIP_FORCE] * 2,
                                    physicsClientId=cid)
        for hook in self.step_hooks:
            hook(self)
        p.stepSimulation(physicsClientId=cid)

    def step(self) -> Reading:
        """Advance one 25 Hz sample (10 physics steps) and return what the robot records."""
        self.sensors.start_sample()
        for k in range(STEPS_PER_SAMPLE):
            self._physics_step((k + 1) / STEPS_PER_SAMPLE)
            self.sensors.accumulate()
        self.t += 1.0 / SAMPLE_HZ
        moved = self.water.update(self, 1.0 / SAMPLE_HZ)
        if moved:
            self._set_kettle_mass()
        for hook in self.sample_hooks:
            hook(self)
        return self.read()

    # ------------------------------------------------------------------ sensing
    def joint_positions(self) -> np.ndarray:
        states = p.getJointStates(self.robot, ARM_JOINTS, physicsClientId=self.cid)
        return np.array([s[0] for s in states])

    def gripper_opening(self) -> float:
        states = p.getJointStates(self.robot, FINGER_JOINTS, physicsClientId=self.cid)
        return float(states[0][0] + states[1][0])

    def grasp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        state = p.getLinkState(self.robot, GRASP_LINK, computeForwardKinematics=True, physicsClientId=self.cid)
        return np.array(state[4]), np.array(state[5])

    def pose(self, entity: str) -> tuple[np.ndarray, np.ndarray]:
        pos, orn = p.getBasePositionAndOrientation(self.bodies[entity], physicsClientId=self.cid)
        return np.array(pos), np.array(orn)

    def grasp_point(self, entity: str) -> np.ndarray:
        """Where the gripper takes hold of an entity (world frame)."""
        pos, orn = self.pose(entity)
        local = {"teabag": (0, 0, 0), "cup": (0, 0, 0.06), "kettle": (0, 0, bodies.KETTLE_HANDLE_HEIGHT),
                 "hand": (0, 0, bodies.HAND_HALF[2])}[entity]
        return np.array(p.multiplyTransforms(pos, orn, local, [0, 0, 0, 1])[0])

    def fingers_touch(self, entity: str) -> bool:
        """Whether a finger touches ``entity`` now (pybullet contact points)."""
        return bool(self.fingers_touching(entity))

    def fingers_touching(self, entity: str) -> set[int]:
        """The finger links that touch ``entity`` now (pybullet contact points)."""
        return {c[3] for c in p.getContactPoints(bodyA=self.robot, bodyB=self.bodies[entity], physicsClientId=self.cid)
                if c[3] in FINGER_LINKS}

    def use_sensors(self, model: SensorModel | None, seed=()) -> None:
        """Read the entities through ``model`` from now on (None or perfect: exactly), its noise
        drawn from a stream of ``seed``."""
        self.noisy = None if model is None or model.is_perfect else NoisySensors(model, ENTITIES, seed)

    def read(self) -> Reading:
        """What the robot senses now: its joints, fingers and grasp point exactly (its own
        kinematics), the entities through its sensors (a position is None while its marker is hidden).
        With noisy sensors every call is one tick of them: read once per sample (``step`` does)."""
        ee_pos, ee_orn = self.grasp_pose()
        positions = {e: self.grasp_point(e) for e in ENTITIES}
        if self.noisy is None:
            entities = self.sensors.values()
        else:
            entities, positions = self.noisy.read(ee_pos, positions, *self.sensors.forces())
        return Reading(self.t, self.joint_positions(), self.gripper_opening(), ee_pos, ee_orn, entities, positions)

    # ------------------------------------------------------------------ water
    def _set_kettle_mass(self) -> None:
        p.changeDynamics(self.bodies["kettle"], -1, mass=bodies.KETTLE_MASS + self.water.kettle_ml / 1000.0,
                         physicsClientId=self.cid)
        p.changeDynamics(self.bodies["cup"], -1, mass=bodies.CUP_MASS + self.water.cup_ml / 1000.0,
                         physicsClientId=self.cid)

    def close(self) -> None:
        if self._kinematics is not None:
            self._kinematics.close()
            self._kinematics = None
        if self.cid is not None and p.isConnected(self.cid):
            p.disconnect(self.cid)
        self.cid = None

    def __enter__(self) -> "TeaWorld":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
