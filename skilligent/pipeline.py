"""The learning pipeline: demonstration files -> segments and primitives -> tuples, clusters,
affordances -> motivation graph -> a model folder.

It composes the stage packages and is the only place that knows how they fit: which demo columns
feed the segmenter, how sensor readings become the affordance stage's variables.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from sklearn.mixture import GaussianMixture

from affordance.calibration import ProbabilityCalibration
from affordance.learning import AffordanceLearner
from affordance.magnitudes import two_log_groups
from affordance.quality import fitted_calibration
from affordance.tuples import TupleSet
from affordance.variables import Variable
from motion.dmp import DMP
from motion.library import MotionLibrary
from motion.reduction import noise_std
from skilligent.clearance import agents_of, learn_clearance
from skilligent.decision import option_id
from skilligent.relations import DEFAULT_RELATIONS, RELATIONS, entity_pairs, named_relations, relation_set, relation_value
from skilligent.skills import EE, Skill, learn_skills, segment_groups, tracked_entities, tracked_positions
from skilligent.step_order import order_groups

JOINTS = [f"q{k}" for k in range(1, 8)]
# Folds of consecutive demos for the calibration map: the usual five of cross-validation.
CALIBRATION_FOLDS = 5
# A load below this is "not carried": the sensor's resolution, not a tuning knob.
WEIGHT_RESOLUTION_KG = 0.005


# The primitives encode the *commanded* gripper opening (what a kinesthetic-teaching button records):
# the measured opening while holding is the object's width, and commanding that would not squeeze.
GRIPPER = "gripper_command"


def gripper_scale(demo) -> float:
    """Factor that brings the gripper command to the joints' typical range in this demo."""
    q = demo.block(JOINTS)
    return float(np.median(np.ptp(q, axis=0))) / max(float(np.ptp(demo.column(GRIPPER))), 1e-9)


def motion_channels(demo) -> np.ndarray:
    """Segmenter and primitive input: the joints and the gripper command scaled to the joints'
    typical range (channels must be commensurate; the scale is the data's, not a constant)."""
    return np.column_stack([demo.block(JOINTS), demo.column(GRIPPER) * gripper_scale(demo)])


@dataclass
class WeightLevels:
    """Discretisation of a load in kg into levels: 0 = not carried, then carried clusters by mass."""

    thresholds: list[float]  # upper bounds of levels 0 .. L-2

    def __call__(self, kg: np.ndarray) -> np.ndarray:
        return np.searchsorted(np.asarray(self.thresholds), np.asarray(kg), side="right").astype(float)

    @property
    def states(self) -> tuple[int, ...]:
        return tuple(range(max(2, len(self.thresholds) + 1)))


def steady(readings: np.ndarray, resolution: float = WEIGHT_RESOLUTION_KG) -> np.ndarray:
    """Mask of readings held steady (within the resolution of both neighbours): a load being
    lifted, set down or poured out is on its way between levels, not a level."""
    w = np.asarray(readings, dtype=float)
    ok = np.zeros(len(w), dtype=bool)
    if len(w) >= 3:
        d = np.abs(np.diff(w))
        ok[1:-1] = (d[:-1] < resolution) & (d[1:] < resolution)
    return ok


EMPTY_HAND_S = 1.0  # every demonstration starts with the hand at rest, holding nothing, this long at least


def load_resolution(series: list[np.ndarray], t: list[np.ndarray]) -> float:
    """The smallest load the readings resolve, kg: the sensor's resolution, or three standard
    deviations of what they read with nothing held (the first second of every demo), whichever is
    larger. With a noisy load cell a load within its noise is no level (sim.noise)."""
    empty = np.concatenate([x[ti - ti[0] < EMPTY_HAND_S] for x, ti in zip(series, t)])
    return max(WEIGHT_RESOLUTION_KG, 3.0 * float(np.std(empty))) if len(empty) > 1 else WEIGHT_RESOLUTION_KG


def weight_levels(readings: np.ndarray, seed: int = 0, resolution: float = WEIGHT_RESOLUTION_KG) -> WeightLevels:
    """Levels from the data: a 1-D GMM over carried loads (above ``resolution``), its size by BIC;
    thresholds halfway between neighbouring level means (and halfway to zero for the lightest).
    Pass steady readings (see :func:`steady`)."""
    carried = np.asarray(readings)[np.asarray(readings) > resolution].reshape(-1, 1)
    if len(carried) < 4:
        return WeightLevels([resolution])
    best = None
    for k in range(1, min(5, len(carried) // 2) + 1):
        # No level narrower than the resolution: loads a few grams apart are one level.
        gmm = GaussianMixture(k, random_state=seed, reg_covar=resolution**2).fit(carried)
        if best is None or gmm.bic(carried) < best.bic(carried):
            best = gmm
    means = np.sort(best.means_.ravel())
    # A load within the resolution is not carried, whatever the lightest level's mean.
    return WeightLevels([max(float(means[0] / 2), resolution)] + [float((a + b) / 2) for a, b in zip(means[:-1], means[1:])])


ERROR_FLOOR = 0.01  # the discrete sensors' least error rate: a reading is never taken as certain
PRIOR_TICKS = 100  # a state's error rate starts as ERROR_FLOOR seen over this many ticks (a Beta prior)


def state_error_rates(series: list[np.ndarray], states: tuple[int, ...]) -> tuple[float, ...]:
    """A discrete reading's error rate in each state, from the recordings: of the ticks whose two
    neighbours both read state z, the share that read otherwise (a flicker; a reading held wrong
    for several ticks is not counted), as a posterior mean under a prior of ``ERROR_FLOOR`` seen
    over ``PRIOR_TICKS`` ticks, and never below ``ERROR_FLOOR`` (docs/design.md, "Sensor noise":
    the load cell reads the light teabag held wrong on 17-31 % of ticks, nothing held on 1 %)."""
    wrong, seen = np.zeros(len(states)), np.zeros(len(states))
    for x in series:
        x = np.asarray(x, dtype=float)
        a, b, c = x[:-2], x[1:-1], x[2:]
        for k, z in enumerate(states):
            both = (a == z) & (c == z) & np.isfinite(b)
            seen[k] += both.sum()
            wrong[k] += (both & (b != z)).sum()
    rates = (wrong + ERROR_FLOOR * PRIOR_TICKS) / (seen + PRIOR_TICKS)
    informative = 1.0 - 1.0 / len(states)
    return tuple(float(min(max(r, ERROR_FLOOR), 0.99 * informative)) for r in rates)


def _discrete_variable(name: str, states: tuple[int, ...], series: list[np.ndarray] | None) -> Variable:
    """A discrete variable; with ``series`` (readings of noisy sensors) its error rate per state."""
    rates = state_error_rates(series, states) if series is not None else ()
    uniform = all(r == ERROR_FLOOR for r in rates)
    return Variable(name, "discrete", states, noise=ERROR_FLOOR, state_noise=() if uniform else rates)


def incidental_noise(changes: np.ndarray, seed: int = 0) -> float:
    """Standard deviation of the changes a segment makes to a distance *incidentally*.

    Over all segments, |Y - Z| of a distance is a mixture: the small changes of segments that do
    not act on that entity (the demonstrator's tremor, the hand turning a little) and the large
    ones of segments that do. A two-component Gaussian mixture on log |Y - Z| separates them; the
    median of the small component, 10^mu, is 0.6745 sigma for zero-mean Gaussian changes. With
    fewer than ten segments, or no clear second component, it returns 0 (no estimate).
    """
    gmm = two_log_groups(changes, 0.0, seed)
    if gmm is None:
        return 0.0
    return float(10 ** gmm.means_.ravel().min() / 0.6745)


def entity_variables(demos, seed: int = 0, segments=None, relations=DEFAULT_RELATIONS, agents=()
                     ) -> tuple[list[Variable], dict, dict[str, WeightLevels]]:
    """The affordance stage's variables: the demo files' entity columns, then the ``relations`` of
    every pair of entities all demos tracked (:mod:`skilligent.relations`: their distance, and
    with "horizontal" also the horizontal distance of each pair without one of ``agents``).

    The person's hand (an agent: no demonstration moved it, :func:`skilligent.clearance.agents_of`)
    moves of its own accord, so where it stands from above says nothing of the task's state; with
    those relations every option read as impossible once the person had moved (docs/design.md).

    A discrete variable errs at ``ERROR_FLOOR``, or, read by noisy sensors (the demos' ``sensors``),
    at the rate per state its recordings show (:func:`state_error_rates`).

    A distance's noise is the larger of the sensor's white noise (from the readings) and, when the
    demos' ``segments`` are given, the incidental change of a segment (:func:`incidental_noise`):
    an effect must stand out from what every segment does to an entity it does not act on.
    """
    columns = [c for c in demos[0].columns if c.get("entity")]
    variables, levels = [], {}
    # A perfect sensor errs at the floor: a level that flickers as the water sloshes at a
    # threshold is the world's doing, not the sensor's; recorded noise is estimated per state.
    noisy = demos_sensors(demos) is not None
    for c in columns:
        name = c["name"]
        if c.get("kind") == "discrete":
            variables.append(_discrete_variable(name, tuple(int(s) for s in c["states"]),
                                                [d.column(name) for d in demos] if noisy else None))
        elif c["unit"] == "kg":
            resolution = load_resolution([d.column(name) for d in demos], [d.t for d in demos])
            held = np.concatenate([d.column(name)[steady(d.column(name), resolution)] for d in demos])
            levels[name] = weight_levels(held, seed, resolution)
            variables.append(_discrete_variable(name, levels[name].states,
                                                [levels[name](d.column(name)) for d in demos] if noisy else None))
        else:
            variables.append(_distance_variable(name, [d.column(name) for d in demos], segments, seed))
    # Relations are context, not effect: a carried entity changes its distance to every other one
    # in a direction the placement sets, and clustering on those signs splits one action into
    # placement-specific clusters (260 clusters instead of 96 on the default demos).
    for name in shared_pairs(demos, relation_set(relations), agents):
        variables.append(_distance_variable(name, [variable_series(d, name) for d in demos], segments, seed,
                                            effect=False))
    return variables, {c["name"]: c for c in columns}, levels


def _distance_variable(name: str, series: list[np.ndarray], segments, seed: int, effect: bool = True) -> Variable:
    sigma = float(np.median([noise_std(x[:, None])[0] for x in series]))
    if segments is not None:
        changes = np.concatenate([x[np.asarray(s)[:, 1]] - x[np.asarray(s)[:, 0]] for x, s in zip(series, segments)])
        sigma = max(sigma, incidental_noise(changes, seed))
    return Variable(name, "continuous", noise=max(sigma, 1e-4), effect=effect)


def _pairs(demo, relations=RELATIONS) -> dict[str, tuple[str, str, str]]:
    return named_relations(entity_pairs(tracked_entities(demo)), relations)


def shared_pairs(demos, relations=DEFAULT_RELATIONS, agents=()) -> list[str]:
    """Names of the entity-pair relations every demo can give (both entities tracked), the
    horizontal ones only between entities not in ``agents``."""
    others = [_pairs(d, relations) for d in demos[1:]]
    return [n for n, (a, b, r) in _pairs(demos[0], relations).items() if all(n in pairs for pairs in others)
            and not (r == "horizontal" and {a, b} & set(agents))]


def variable_series(demo, name: str) -> np.ndarray:
    """A variable's raw values over a demo, shape (n,): its column, or an entity-pair relation
    computed from the tracked positions."""
    pair = _pairs(demo).get(name)
    if pair is None:
        return demo.column(name)
    a, b, relation = pair
    return relation_value(tracked_positions(demo, a), tracked_positions(demo, b), relation)


def entity_values(demo, variables: list[Variable], levels: dict[str, WeightLevels]) -> np.ndarray:
    cols = []
    for v in variables:
        x = variable_series(demo, v.name)
        cols.append(levels[v.name](x) if v.name in levels else x)
    return np.column_stack(cols)


def _agreed(found: dict, what: str, fix: str):
    """The one value every demo has (``found``: demo id -> value), or ValueError naming those that differ."""
    first_id, first = next(iter(found.items()), (None, None))
    odd = [i for i, v in found.items() if v != first]
    if odd:
        raise ValueError(f"the demos were recorded with different {what} ({odd[:3]} differ from {first_id}); {fix}")
    return first


def demos_physics(demos) -> dict:
    """The physics settings the demos were recorded with (sim.physics); all must agree, since the
    models will be run in that world."""
    from sim.physics import physics_settings

    settings = {d.id: physics_settings(d.meta.get("world")) for d in demos}
    return _agreed(settings, "physics settings", "learn from one world at a time") if settings else physics_settings(None)


def demos_sensors(demos) -> dict | None:
    """The sensor model the demos were recorded with (sim.noise; None: perfect); all must agree,
    since the models will be run with the same sensors."""
    return _agreed({d.id: d.meta.get("sensors") for d in demos}, "sensors", "learn from one sensor model at a time")


def demos_hash(demos) -> str:
    h = hashlib.sha256()
    for d in demos:
        h.update(d.id.encode())
        h.update(np.ascontiguousarray(d.data).tobytes())
    return h.hexdigest()


@dataclass
class LearnedModels:
    library: MotionLibrary
    variables: list[Variable]
    levels: dict[str, WeightLevels]
    tuples: TupleSet
    learner: AffordanceLearner
    affordance_of_tuple: np.ndarray
    sequences: list[list[str]]
    skills: dict[str, Skill]
    agents: list[str] = field(default_factory=list)  # entities that move of their own accord
    calibration: ProbabilityCalibration | None = None  # of the action probability, learned out of fold


def learn_models(demos, seed: int = 0, progress: Callable[[str], None] | None = None,
                 relations=DEFAULT_RELATIONS, precondition: str = "pooled", ramp_bounds: bool = False) -> LearnedModels:
    """Run stages 2-5 on loaded demos (no files written); ``progress`` is told each stage as it
    begins; ``relations`` are the entity-pair relations that are variables (:mod:`skilligent.relations`);
    ``precondition`` is the affordances' (:class:`affordance.learning.AffordanceLearner`);
    ``ramp_bounds`` whether the gripper's acts bound their primitives (:class:`motion.library.MotionLibrary`)."""
    say = progress or (lambda stage: None)
    say(f"segmenting {len(demos)} demonstrations and fitting the primitives")
    # The gripper command is the last motion channel; a grasp closes the hand in one primitive.
    # Each primitive also learns the grasp point's path, which the arm follows (skilligent.agent, "Motion").
    # The tea primitives keep the similarity map for moved goals: with the least-deformation blend
    # (the DMP default) the committed models served 108 against 114 of 120 development episodes,
    # losing moved-cup trials (docs/design.md, "New goals and starts").
    reach = DMP(goal_scaling="similarity")
    # The grasp point's path keeps the vertical upright: turned about it, scaled along it apart
    # (docs/design.md, "Motion": a carry restarted from above swung into the cup by the similarity).
    # Demos that touch the entities in another order are another kind (skilligent.step_order).
    # With ramp_bounds a gripper act also starts and ends its primitive (motion.ramps.bound_by_ramps):
    # measured and left out as the default (docs/design.md, "Decisions").
    library = MotionLibrary(dmp=reach, path_dmp=DMP(goal_scaling="upright"), whole_ramps=[len(JOINTS)],
                            ramp_bounds=ramp_bounds).fit(
        [(d.t, motion_channels(d)) for d in demos], paths=[d.block(EE) for d in demos], groups=order_groups(demos))
    say(f"{len(library.primitives_)} primitives; clustering the effects and learning the affordances")
    entities = [e for e in tracked_entities(demos[0]) if all(e in tracked_entities(d) for d in demos)]
    tracks = [{e: tracked_positions(d, e) for e in entities} for d in demos]
    # Who moves of their own accord (skilligent.clearance): their horizontal relations are left out.
    agents = agents_of(tracks, [(k, int(a), int(b)) for k, segs in enumerate(library.segments_) for a, b in segs],
                       seed) if "horizontal" in relations else []
    variables, _, levels = entity_variables(demos, seed, library.segments_, relations, agents)
    sets = []
    for k, d in enumerate(demos):
        values = entity_values(d, variables, levels)
        sets.append(TupleSet.from_segments(variables, values, library.segments_[k], library.segment_names(k)))
    tuples = TupleSet.concatenate(sets)
    # A motion appears at most once per demo: with fewer than three demos, ask for all of them.
    learner = AffordanceLearner(min_support=min(3, len(demos)), seed=seed, precondition=precondition).fit(tuples)
    demo = np.concatenate([np.full(len(s), k) for k, s in enumerate(sets)])
    calibration = fit_calibration(learner, tuples, np.arange(len(tuples)), demo)
    say(f"{len(learner.affordances_)} affordances; learning the skills and the motivation graph")
    # Skills per primitive, and per option (affordance, primitive) from its own members: "descend
    # over the cup" ends at another height with the kettle in hand than with the teabag.
    groups = segment_groups(library.segments_, [library.segment_names(k) for k in range(len(demos))])
    where = [(k, int(a), int(b)) for k, segs in enumerate(library.segments_) for a, b in segs]
    options, primitives = {}, {}
    for aff, cluster in zip(learner.affordances_, learner.clusters_):
        for action in aff.actions:
            key = options[(cluster, action)] = option_id(aff.name, action)
            groups[key] = [where[i] for i in learner.clustering_.members_[cluster] if tuples.labels[i] == action]
            primitives[key] = action
    skills = learn_skills(demos, groups, primitives)
    # What each skill keeps clear, and who moves of their own accord (skilligent.clearance).
    keeps, agents = learn_clearance(tracks, groups, seed)
    for key, skill in skills.items():
        skill.keeps = keeps[key]
    # The graph's nodes are options (skilligent/decision.py says why); tuples of clusters too small
    # for an affordance drop out of the sequences (no node to visit).
    ids = [options.get((int(c), lab)) for c, lab in zip(learner.clustering_.labels_, tuples.labels)]
    sequences, start = [], 0
    for s in sets:
        sequences.append([i for i in ids[start:start + len(s)] if i is not None])
        start += len(s)
    return LearnedModels(library, variables, levels, tuples, learner, learner.clustering_.labels_, sequences, skills,
                         agents, calibration)


def fit_calibration(learner: AffordanceLearner, tuples: TupleSet, indices, recording) -> ProbabilityCalibration:
    """The action probability's calibration map (affordance.calibration) from the tuples ``indices``:
    every fold of consecutive recordings (``recording``: each tuple's demo index) is predicted by
    affordances learned, with ``learner``'s settings, from the other folds."""
    settings = {k: getattr(learner, k) for k in ("smoothing", "coverage", "dead_band_factor", "min_support", "seed",
                                                 "precondition")}

    def learn(ts: TupleSet) -> list:
        try:
            return AffordanceLearner(**settings).fit(ts).affordances_
        except ValueError:  # the other folds hold no cluster with enough tuples: nothing to predict with
            return []

    return fitted_calibration(learn, tuples, indices, recording, CALIBRATION_FOLDS)


def summary_json(models: LearnedModels) -> str:
    return json.dumps({"primitives": len(models.library.primitives_), "tuples": len(models.tuples),
                       "affordances": len(models.learner.affordances_), "purity": models.learner.clustering_.purity_})
