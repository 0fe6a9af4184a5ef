"""The skill-inference loop (paper section II-B.3, Fig. 4): sense, decide, move, at 25 Hz.

Every tick the agent turns the robot's readings into evidence, evaluates every affordance in one
batched call, propagates motivation over the graph and either keeps the running skill or starts
the most motivated one. A skill is a primitive's DMP started from the current state towards a goal
in its learned frame (:mod:`skilligent.skills`); the goal follows the entity while it moves.

Choices (docs/design.md, "Skill inference"):

* A running skill is judged by what it must *keep*: the contacts its affordance's effect pattern
  leaves unchanged (``0``). What it changes is in progress, distances change along any motion,
  and a load level dips whenever a held object is set down or pressed, so their evidence says
  nothing against it mid-way. The running option's mhat is the product over those variables,
  P(Y_keep in post | Z, a), exact in the BN (the other Y_j are summed out). A snatched teabag
  breaks "teabag in hand".
* Pre-emption: when what the running skill must keep is lost, i.e. its keep probability has
  fallen ``margin`` (10) times below its value when the skill started, for ``patience`` (3)
  consecutive ticks, the most motivated other option takes over if it is more motivated, with
  every node a source of motivation (the robot's place in the task is unknown now). Until that
  skill completes, the robot keeps re-planning: any option 10x more motivated than the running
  one (judged now by its whole action probability) takes over (the person may still be holding
  the teabag when the first choice is made). A fall relative to the
  start, not an absolute level: a variable that was already off when the skill began must not make
  it pre-emptible. A skill that commands the fingers wider than they were when it started lets go
  of what it holds on purpose (an efference copy): the contacts it loses then are its own doing
  and do not pre-empt it (the release of the kettle was pre-empted a tick before it ended, and the
  clearance moves after it were skipped).
* Motion: a primitive with a task-space path (``Primitive.path``, the grasp point's DMP, learned
  from the same segment) moves the grasp point along that path, started at the measured grasp
  point and heading for the skill's goal; its joint DMP gives the posture (the IK's null-space
  target), the hand's orientation (its forward kinematics) and the gripper. A joint-space DMP
  heading for a new goal takes a path of its own: carrying the kettle to a cup set down nearer it,
  it swung the kettle's body into the cup's rim. Without a path, or without forward kinematics,
  the joint DMP drives the arm directly.
* A skill completes when its DMP has run its duration and settled and the measured arm and fingers
  have come to rest (or after 2 durations).
* Order: after a skill, a successor of its option in the graph is chosen if its mhat is within
  ``margin`` (10x) of the most motivated option's, both in a lenient view: postconditions widened
  to tolerance intervals (:mod:`affordance.tolerance`; an interval estimated from 35 tuples covers
  fewer new placements than it covers of its own tuples), and robust to a placement outside an
  option's learned ranges (``OUTLIER``; an unseen placement often puts the successor a millimetre
  outside): one surprise per placement, whatever the number of the option's unfixed distances it
  puts out of range (``outliers="placement"``: of fixed probability,
  :meth:`AffordanceEvaluator.placement_robust`), that
  surprise's probability read from the demonstrated next steps (``"successors"``, the default:
  whether the placement is new is one question for all options,
  :func:`affordance.inference.novelty_posterior`),
  or one per reading (``"reading"``, the earliest view). Among several successors, the one of highest
  robust probability times the count of its edge (the transition prior: with the weight unseen,
  pouring on and tilting back look alike). The demonstrated order is left only when the situation
  clearly says so (a person did the next step). When no option is motivated at all (every m exactly
  zero: an effect interval that misses a postcondition gives exactly 0, which is routine once a
  person has intervened), the successor is weighed against the task's first step (the start of the
  graph's most frequent path): continue the demonstrated order or start over. With rule
  ``start_over`` the same holds when the most motivated option is not a successor and the lenient
  view finds it ``margin`` times less probable than its own best: models learned from noisy
  readings are wider, so an option outside a fixed interval keeps 1e-39 instead of exactly 0, and
  that beat the first step after a knocked teabag. With rule ``pass_over``, when
  no successor is within ``margin``, their own successors are weighed the same way: a step that
  cannot run (the kettle set down off where its last bit was learned) is passed over for the one
  after it rather than for whatever is most motivated elsewhere. With rule ``first_step``, the
  episode's start is weighed the same way, its successors the steps the demonstrations began with
  (the graph's ``starts`` counts): demonstrations in two orders begin in two ways, and a grasp
  learned from near its object alone reads as afforded from the home pose too. MVP's forward flow
  alone lets an option two steps ahead win whenever it is a little more probable, and skipping a
  clearance move (lift after letting go) drags the open hand through the kettle.
* No immediate repeat: right after a skill completes, options executing the same primitive, or
  the one before it, are not candidates (in the aligned demonstrations every primitive occurs
  once per service; A, B, A, B is a loop, not a task). A DMP run again from its own goal does
  nothing, or, with a goal relative to its start, pushes the same distance further (into the table).
* Hand state: with the hand commanded open nothing is held, so no option whose primitive was
  demonstrated starting with the hand closed (carrying, pouring, handing over, letting go) is a
  candidate. The robot knows its own command (proprioception); contact and weight may be missing,
  and without them "at the cup, open" and "at the cup, holding it" differ in no entity variable.
  Open and closed are the two halves of the commanded range the primitives span. The converse is
  not a rule: a skill demonstrated from an open hand may start closed (it opens on the way).
* Yield: a running skill watches the entity-pair distances its demonstrations kept
  (``Skill.keeps``, :mod:`skilligent.clearance`; a pour keeps the cup where it is relative to the
  person's hand). When one changes by more than the demonstrations' jitter for ``YIELD_TICKS``
  ticks, and the change is someone else's doing (an entity moved that the robot does not hold),
  the skill yields: a spring (the primitive's DMP without its forcing term) takes the arm back to
  where the skill started, i.e. to where the skill before it ended, recomputed from the entities
  now, so that the kettle tilts back and follows a cup carried away. Once the intruder is back
  where it was, or withdrawn, and nothing has moved for ``STILL_TICKS``, the robot decides again
  from the graph as if the skill before had just completed (the yielded skill is usually chosen
  again, from its start). A skill that was started by a pre-emption, or first, goes back to its
  recorded start.
* Rise first (rule ``rise_first``): an empty-hand skill (demonstrated with the hand open from
  start to end) whose demonstrations came down onto their goal (the approach to the teabag, from
  above) and that starts below that line of
  approach (after a lift yielded to a snatch, 6 cm over the table beside where the person puts
  the teabag) first rises straight up until its goal lies below the hand at the demonstrated
  angle of descent (at most as high above the goal as the demonstrations began), then runs from
  there. Started low, the path's similarity map turns the descent sideways: the open fingers
  then travel along the table at the pre-grasp height and push or tip the teabag over.
* Recognise (rule ``recognise``): a completed skill is the option of its primitive whose effect
  pattern the skill's transition showed in contact and load, the clusters' own reading; the one
  started if it fits or none does. The kettle grasp the load cell felt at once and the one it did
  not are sibling options with different successors; going on from the one planned, the robot
  skipped the lift that only the other is followed by and dragged the kettle to the cup. Done
  takes both: a task ends where the planned and the seen option both ended demonstrations.
* Held frame (rule ``held_frame``): a skill that began, in most of its demonstrations, with the
  fingers on an object (``Skill.holds``), started with the fingers on it, moves its goal up or
  down by how the object sits in the hand now against then, so the object ends at the height
  theirs did: the set-down leaves the kettle on the table, not a centimetre above it.
* Break loops (rule ``break_loops``): when a primitive completes for the third time since the
  last yield and nothing new was completed between (:func:`skilligent.loops.stalled_rounds`), a
  step failed that the demonstrated way on does not recover from: every option of the rounds'
  primitives is ruled out, so the most motivated of the others starts. Primitives, not options:
  a round that goes through another sibling option of the same primitive (the kettle grasp of
  another effect cluster) is the same round. A second loop ends the episode: the robot stops and
  says so (``gave_up``) instead of going round until the time limit. A person's intervention (a
  yield) starts the count again, so fetching a teabag snatched again and again is no loop.
* Let go again (rule ``let_go_again``): a skill that opened the hand on something completes
  while the contact its effect ends is still read. The step failed: a finger caught on what it
  let go of (traced: the kettle's handle bar, held off the hand's centre, is pushed by one finger
  as the fingers even out, then caught on its edge: the opening finger drags the kettle 3 cm and
  the hand lifts it as it rises). The open hand makes the skill's own demonstrated
  movement once more from where it is (the kettle's release goes down 9 mm), which slides the
  finger off the edge; still touched after that, the demonstrated next step of most counts
  starts, afforded or not, since an open hand that has let go twice holds nothing, and that step
  takes the hand away. A missing contact reading is no failure.
* MVP's source: the option running, or executed last, is fully active (w = 1) whatever its
  mhat now, so motivation flows to its successors in the graph (graphs.MotivationOperator).
* Done: after completing an option, with its affordance's own (most common) primitive, at which
  the demonstrations ended at least as often as they went on (graph node attribute ``ends``). The
  robot decides from its own sensing and the graph, never from task predicates.
"""
from __future__ import annotations

from typing import Callable, Iterable, Mapping, Sequence

import numpy as np

from affordance.effects import pattern_signs
from affordance.inference import AffordanceEvaluator, mix_placement, novelty_posterior
from affordance.tolerance import with_tolerance_intervals
from affordance.variables import is_missing
from skilligent.clearance import Watch
from skilligent.decision import Decider, option_id
from skilligent.episode import run_episode
from skilligent.explain import explain_tick
from skilligent.grasp_yaw import HandGeometry, clearing_yaw, turned
from skilligent.loops import stalled_rounds
from skilligent.recognition import Recognition
from skilligent.relations import RELATIONS, distance, named_relations, pair_values
from skilligent.rules import DEFAULT_OUTLIERS, DEFAULT_RULES, OUTLIER_MODES, RULES, rule_set
from skilligent.running_skill import RunningSkill, rise_point, spring
from skilligent.skills import Skill
from skilligent.trace import Trace

# Names of the agent's collaborators that users reach through this module (Agent, run_episode and
# the rules are its interface; the others live in modules of their own).
__all__ = ["Agent", "DEFAULT_OUTLIERS", "DEFAULT_RULES", "FILL_TICKS", "OUTLIER", "OUTLIER_MODES", "RULES", "Trace",
           "feels_load", "rule_set", "run_episode"]

DT = 1.0 / 25.0
RECENT = 2  # the last this many completed primitives are not candidates for the next skill
YIELD_TICKS = 2  # ticks a kept relation must stay broken before the skill yields (one bad reading is not enough)
OUTLIER = 1e-3  # probability that a distance reading lies outside what the affordance was learned on
SUBSTEPS = 2  # RK4 steps per tick (a stepper splits them further where a very short skill needs it)
# Ticks a hidden marker's last seen position stands in for it in the evidence (rule fill_gaps): a
# short occlusion (motion capture's are 2-6 ticks here, sim.noise) is filled as the demo files are;
# a longer one is missing evidence, since the entity may have moved meanwhile.
FILL_TICKS = 12


class Agent:
    """The robot's skill inference over a loaded model folder.

    Parameters
    ----------
    models : ModelFolder
    ik : callable (position (3,), orientation (4,), rest (7,)) -> joints (7,)
        The arm's inverse kinematics.
    decay : float
        MVP decay d.
    margin : float
        Pre-emption margin: the factor by which the running skill's "keep" probability must fall
        below its value when the skill started.
    patience : int
        Ticks the fall must last.
    unavailable : iterable of str
        Sensors the robot does not have (their readings are missing).
    fk : callable joints (7,) -> (position (3,), orientation (4,)), optional
        The arm's forward kinematics. With it, primitives that have a task-space path follow it
        (see "Motion"); without, every skill moves in joint space.
    rules : iterable of str
        The rules on top of the paper's choice that are on, among ``RULES`` (default
        ``DEFAULT_RULES``): ``order`` (the
        demonstrated successor unless something is ``margin`` times more probable), ``no_repeat``,
        ``hand_state``, ``preemption`` (a running skill that lost what it must keep gives way) and
        ``replanning`` (after a pre-emption, a clearly better option takes over), ``yield``,
        ``turn_grasp``, ``rise_first``, ``recognise``, ``held_frame``, ``fill_gaps`` (a marker
        hidden for up to ``FILL_TICKS`` ticks is read at its last seen position, as the demo files
        fill it; with perfect sensors nothing is hidden), ``start_over`` (a most motivated option
        off the demonstrated order that the lenient view finds ``margin`` times less probable than
        its own best counts as nothing motivated, see "Order"), ``pass_over`` (a demonstrated
        successor that cannot run is passed over for one of its own successors that can, see
        "Order"), ``break_loops`` (a primitive completed three times with nothing new between:
        the rounds' primitives are ruled out, a second loop ends the episode, see "Break loops"),
        ``first_step`` (the order rule at the episode's start, see "Order"), ``let_go_again`` (a
        skill that let go of something still touched runs once more, see "Let go again") and
        ``calibrated``
        (the action probabilities through the models' calibration map,
        :mod:`affordance.calibration`, before MVP). With none, the option of highest m starts
        whenever the robot is idle and every skill runs to completion.
    mvp : {"recursion", "source"}
        How motivation flows from the active option (:class:`graphs.MotivationOperator`).
    plan : sequence of str, optional
        Option ids to execute in this order, with no inference: an affordance's skill "executed
        alone" (the paper's Fig. 9a). The agent is done when the last one completes.
    hand : HandGeometry, optional
        The hand's and the entities' sizes, for ``turn_grasp`` (:mod:`skilligent.grasp_yaw`): the
        open hand going down to a turnable object turns a quarter when that clears a neighbour
        the demonstrated yaw would strike. Without it the rule does nothing.
    outliers : {"placement", "successors", "reading"}
        The order rule's view of distances outside an option's learned ranges (see "Order");
        ``DEFAULT_OUTLIERS``, "successors", by default.
    explain_at : sequence of float
        Times (s) whose first decision tick at or after is explained in ``trace.explanations``
        (:mod:`skilligent.explain`; ``skilligent run --explain``).
    """

    def __init__(self, models, ik: Callable, decay: float = 0.5, margin: float = 10.0, patience: int = 3,
                 unavailable: Iterable[str] = (), fk: Callable | None = None,
                 rules: Iterable[str] = DEFAULT_RULES, mvp: str = "recursion", plan: Sequence[str] | None = None,
                 hand: HandGeometry | None = None, outliers: str = DEFAULT_OUTLIERS,
                 explain_at: Sequence[float] = ()):
        if outliers not in OUTLIER_MODES:
            raise ValueError(f"outliers must be one of {OUTLIER_MODES}, got {outliers!r}")
        self.outliers = outliers
        self.rules = frozenset(rule_set(rules))
        self.hand = hand
        # The action probabilities through the models' calibration map (affordance.calibration).
        self._calibration = getattr(models, "calibration", None) if "calibrated" in self.rules else None
        if "calibrated" in self.rules and self._calibration is None:
            # Otherwise an ablation labelled "calibrated" would run on the raw probabilities.
            raise ValueError("the rule 'calibrated' needs models with a calibration map (calibration.yaml)")
        self._yaw = 0.0  # the running skill's turn of the hand about the vertical (see "Grasp yaw")
        self._loaded: bool | None = None  # the arm feels a load (None: no weight read; see "Yield")
        self.models = models
        self.ik, self.fk = ik, fk
        self.margin, self.patience = margin, patience
        self.decider = Decider(models.affordances, models.graph, models.weight_levels, decay, unavailable, mvp)
        self.names = self.decider.options  # option ids, the rows of every array below
        self.primitives = {p.name: p for p in models.library.primitives_}
        self.scale = models.gripper_scale
        ev = self.decider.evaluator
        # The order rule's view (see "Order"): the same networks with tolerance intervals, rows in
        # the same order as the decider's.
        self._lenient = AffordanceEvaluator([with_tolerance_intervals(a) for a in models.affordances], effects=True)
        # What a running skill must keep: the contacts its effect pattern leaves unchanged. Distances
        # change along the way as a matter of course, and a load level dips when a held object is
        # set down or pressed (a negative load reads "not carried"); contact says it is still held.
        discrete = np.array([v.discrete and v.name not in self.decider.levels for v in ev.variables])
        patterns = [models.affordances[i].cluster.get("pattern") for i, _ in ev.options]
        signs = np.array([pattern_signs(p) if p else np.zeros(len(discrete), dtype=int) for p in patterns])
        learned = np.array([bool(p) for p in patterns])[:, None]  # options with an effect pattern
        self._invariant = (signs == 0) & learned & discrete
        self._uses = np.array(self.decider.primitives, dtype=object)
        # What each option lets go of (see "Let go again"): the contacts its effect pattern ends.
        self._ends_contact = (signs < 0) & discrete
        self._variable_names = [v.name for v in ev.variables]
        self._again: RunningSkill | int | None = None  # a let-go to do again, or the step after it
        self._recognition = Recognition(models.affordances, ev.options, [v.name for v in ev.variables if v.discrete])
        G, option_of = models.graph, self.decider.option_of_node
        # Done after an option at which the demonstrations ended at least as often as they went on.
        self._terminal = {option_of[n] for n in G.nodes if G.nodes[n].get("ends", 0) >= max(1, sum(
            d.get("count", 0) for _, _, d in G.out_edges(n, data=True)))}
        row = {o: r for r, o in enumerate(self.names)}
        # Successor rows of every option, with how often the demonstrations took that edge (a
        # graph written by hand may leave counts out: every edge then counts once).
        self._successors = {option_of[u]: [(row[option_of[v]], float(G[u][v].get("count", 1)))
                                           for v in G.successors(u) if option_of[v] in row] for u in G.nodes}
        # The episode's start as the order rule's source (see "Order"): the first steps, by how
        # many demonstrations began with each.
        starts = [n for n in G.nodes if G.nodes[n].get("starts", 0) > 0 and option_of[n] in row]
        self._first_steps = ([(row[option_of[n]], float(G.nodes[n]["starts"])) for n in starts]
                             if "first_step" in self.rules else [])
        # Which options presuppose a closed hand (see "Hand state"), in the motion layer's units.
        grip = np.array([[p.dmp.start_[-1], p.dmp.goal_[-1]] for p in models.library.primitives_])
        self._half_open = 0.5 * (grip.max() + grip.min())
        self._holds = np.array([self.primitives[p].dmp.start_[-1] < self._half_open for p in self._uses])
        self.trace = Trace(self.names)
        self.running: RunningSkill | None = None
        self.done = False
        self.gave_up: tuple[str, ...] | None = None  # the loop it stopped in (rule break_loops)
        self._x: np.ndarray | None = None
        self._xd: np.ndarray | None = None
        self._path_v: np.ndarray | None = None  # the grasp point's commanded velocity (a pre-empting path starts with it)
        self._streak = 0
        self._recent: list[str] = []  # the primitives of the last completed skills, newest last
        self._completed: list[str] = []  # the primitives completed since the last yield (rule break_loops)
        self._ruled_out: set[str] = set()  # the primitives of a loop broken since the last yield (rule break_loops)
        self._active: str | None = None  # the option executed last (MVP's source)
        self._pairs: dict[str, tuple[str, str, str]] | None = None  # pair relations that are variables
        self._pair_of: dict[str, tuple[str, str]] = {}  # their names
        self._last_done: RunningSkill | None = None  # the skill completed last
        self._broken_streak = 0  # ticks the running skill's kept relations have been broken
        self._seen: dict[str, np.ndarray] = {}  # every entity's last seen position
        self._hidden: dict[str, int] = {}  # ticks each entity's marker has been hidden
        self._evidence: dict = {}  # this tick's evidence (readings, None where missing or unavailable)
        self._explain_at = sorted(float(t) for t in explain_at)  # times still to explain (skilligent.explain)
        self._plan = None if plan is None else [self.names.index(_known(o, self.names)) for o in plan]
        if self._plan == []:
            raise ValueError("plan: no option to execute")

    # ------------------------------------------------------------------ one tick
    def act(self, t: float, q: np.ndarray, ee: np.ndarray, positions: Mapping[str, np.ndarray],
            readings: Mapping[str, float], events: str = "", gripper: float | None = None) -> tuple[np.ndarray, float]:
        """Decide and move for one tick.

        Parameters
        ----------
        t : float
        q : array, shape (7,)
            Measured joints.
        ee : array, shape (3,)
            Grasp point position.
        positions : mapping entity -> array, shape (3,), or None
            Tracked entity positions (None while an entity's marker is hidden).
        readings : mapping variable -> value
            Entity variables (NaN or None when missing).
        events : str
            What the world reports happened since the last tick (for the trace).
        gripper : float, optional
            Measured finger opening, m (a skill completes once the fingers are still too).

        Returns
        -------
        q_command : array, shape (7,)
        gripper : float
            Commanded opening, m (both fingers together).
        """
        if self._x is None:
            # The gripper at rest: the first primitive's demonstrated start (open).
            self._x = np.concatenate([q, [self.models.library.primitives_[0].dmp.start_[-1]]])
            self._xd = np.zeros_like(self._x)
        if self.running is not None:
            self.running.observe(np.asarray(q, dtype=float), gripper)
        ev = self.decider
        # Goals follow the last seen position of an entity whose marker is hidden (sim.noise); so
        # does the evidence for a short while (rule fill_gaps), and the yield's watch takes a
        # hidden one as missing.
        self._seen.update({e: np.asarray(x, dtype=float) for e, x in positions.items() if x is not None})
        self._hidden = {e: 0 if x is not None else self._hidden.get(e, 0) + 1 for e, x in positions.items()}
        where = self._seen
        if "fill_gaps" in self.rules:
            readings, sensed = self._filled(readings, positions, ee)
        else:
            sensed = positions
        evidence = self.sense(readings, sensed)
        self._loaded = feels_load(evidence)
        self._evidence = evidence  # what a skill starting this tick reads (see "Held frame")
        P = ev.evaluator.variable_probabilities(evidence)
        mhat = np.prod(P, axis=1)
        if self._calibration is not None:  # the order is kept, the motivations' ratios change
            mhat = self._calibration.transform(mhat)
        tags = [events] if events else []
        tags += self._settle(evidence, positions, where, ee, gripper)
        m = self._decide(P, mhat, evidence, where, ee, gripper, tags)
        if self.running is not None and self.running.pre is None:
            self.running.pre = evidence  # the skill's pre-configuration (see "Recognise")
        q_command = None
        if self.running is not None:
            self._update_goal(where)
            for _ in range(SUBSTEPS):
                self._x, self._xd, _ = self.running.stepper.step(DT / SUBSTEPS)
            q_command = self._follow_path(self.running)
        tr = self.trace
        if self._explain_at and t >= self._explain_at[0] - 1e-9:
            # Every asked time this tick reaches is answered by it.
            self._explain_at = [at for at in self._explain_at if t < at - 1e-9]
            tr.explanations.append(explain_tick(
                t, self.names, P, mhat, m, [v.name for v in ev.evaluator.variables], evidence,
                self.running.option if self.running else None, self._active,
                [r for r, _ in self._successors.get(self._active, [])], "; ".join(tags)))
        tr.t.append(t)
        tr.running.append(self.running.option_id if self.running else "")
        tr.primitive.append(self.running.primitive if self.running else "")
        tr.events.append("; ".join(tags))
        tr.mhat.append(mhat)
        tr.m.append(m)
        if q_command is None:
            q_command = self._x[:7].copy()
        return q_command, float(self._x[7] / self.scale)

    def _settle(self, evidence: Mapping, positions: Mapping, where: Mapping, ee: np.ndarray,
                gripper: float | None) -> list[str]:
        """What became of the running skill since the last tick, as trace tags: a retreat whose
        intervention is over is cleared, a rise hands over to its skill, a finished skill completes
        (and may end the task), and a skill whose kept relations someone broke yields."""
        tags = []
        if self.running is not None and self.running.retreat:
            # Back where the yielded skill started: decide again once the intervention is over.
            clear = self.running.watch.clear(positions)  # every tick: it follows the intruder meanwhile
            if clear and self.running.finished:
                tags.append(f"clear {self.running.option_id}")
                self.running = None
        elif self.running is not None and self.running.rising and self.running.finished:
            rise = self.running
            tags.append(f"risen {rise.option_id}")
            self._start(rise.option, ee, where, gripper, rise=False)
            self.running.previous, self.running.preempting = rise.previous, rise.preempting
        elif self.running is not None and self.running.finished:
            run = self.running
            happened = run.option_id
            if "recognise" in self.rules and run.pre is not None:
                happened = self.names[self._recognition.happened(run.option, run.pre, evidence)]
            tags.append(f"complete {run.option_id}" + (f" as {happened}" if happened != run.option_id else ""))
            self._active = happened
            self._recent = (self._recent + [run.primitive])[-RECENT:]
            self._last_done = run
            # Done where the demonstrations ended, by both what was meant and what was seen: one
            # tick's reading (a contact lost as the cup touches the table) must not end the task.
            ended = run.option_id in self._terminal and happened in self._terminal
            if ended if self._plan is None else not self._plan:
                self.done = True
                tags.append("done")
            self._note_completed(run.primitive, tags)
            if "let_go_again" in self.rules and (run.lets_go or run.again) and not self.done:
                self._let_go_check(run, evidence, where, tags)
            self.running = None
        elif self.running is not None and self.running.watch is not None:
            broken = self.running.watch.broken(positions, ee)
            self._broken_streak = self._broken_streak + 1 if broken else 0
            if self._broken_streak >= YIELD_TICKS:
                # Only for someone else's doing: a relation the robot changes itself is no intrusion.
                if self.running.watch.blame(positions, ee):
                    tags.append(f"yield {self.running.option_id} ({', '.join(self.running.watch.intruders)})")
                    self._yielded()
                    self._retreat(ee, where)
        return tags

    def _note_completed(self, primitive: str, tags: list[str]) -> None:
        """Count ``primitive`` as completed since the last yield (rule ``break_loops``): a first
        loop's primitives are ruled out, a second loop ends the episode as given up."""
        self._completed.append(primitive)
        loop = stalled_rounds(self._completed) if "break_loops" in self.rules and not self.done else None
        if loop is None:
            return
        if not self._ruled_out:
            self._ruled_out, self._completed = set(loop), []
            tags.append(f"loop: {' -> '.join(loop)} ruled out")
        else:
            self.done, self.gave_up = True, loop
            tags.append(f"give up: {' -> '.join(loop)} again and again")

    def _let_go_check(self, run: RunningSkill, evidence: Mapping, where: Mapping, tags: list[str]) -> None:
        """After a let-go ``run`` (rule ``let_go_again``): with what it let go of still touched,
        its own movement once more; after that second time, the demonstrated next step of most
        counts, afforded or not (the hand, open twice, holds nothing: it takes the hand away)."""
        held = [e for e in self._still_touched(run.option, evidence) if where.get(e) is not None]
        if not held:
            return
        tags.append(f"{held[0]} still touched")
        if not run.again:
            self._again = run
        elif self._successors.get(run.option_id):
            self._again = max(self._successors[run.option_id], key=lambda rc: rc[1])[0]

    def _still_touched(self, row: int, evidence: Mapping) -> list[str]:
        """The entities whose contact option ``row``'s effect ends and ``evidence`` still reads (a
        missing reading is no contact: nothing says the step failed)."""
        names = [self._variable_names[i] for i in np.flatnonzero(self._ends_contact[row])]
        return [n.removesuffix("_contact") for n in names if evidence.get(n) is not None and evidence[n] >= 0.5]

    def _yielded(self) -> None:
        """Someone intervened: what follows is no loop of the robot's own (rule ``break_loops``), and
        the situation is no longer the one the demonstrations began in (rule ``first_step``)."""
        self._completed, self._ruled_out = [], set()
        self._first_steps = []
        self._again = None

    def _decide(self, P: np.ndarray, mhat: np.ndarray, evidence: Mapping, where: Mapping, ee: np.ndarray,
                gripper: float | None, tags: list[str]) -> np.ndarray:
        """Start the next skill when idle, or pre-empt the running one that lost what it must keep
        (tags appended for the trace); returns the motivations m of this tick, shape (n_options,)."""
        ev = self.decider
        p_sel = mhat.copy()
        keep = 1.0
        pre_emptible = self.running is not None and not self.running.retreat
        if pre_emptible and "preemption" in self.rules:  # what it must keep matters to pre-emption alone
            r = self.running.option
            keep = float(np.prod(P[r, self._invariant[r]]))
            if self.running.keep_at_start is None:
                self.running.keep_at_start = keep
            if not self.running.preempting:
                # Re-planning after a surprise judges the running option by the whole situation.
                p_sel[r] = keep
        active = self._active if self.running is None else self.running.option_id
        if self.running is not None and self.running.preempting:
            active = None
        m = ev.motivation(p_sel, active)
        if not self.done:
            if self.running is None and self._plan is not None:
                if self._startable(self._plan[0], where, tags):
                    self._start(self._plan.pop(0), ee, where, gripper)
                    tags.append(f"start {self.running.option_id}")
            elif self.running is None and isinstance(self._again, RunningSkill):
                # A let-go that left its object touched (see "Let go again"): its own movement
                # once more.
                self._let_go_again(self._again, ee)
                self._again = None
                tags.append(f"start {self.running.option_id} again")
            elif self.running is None:
                # The order rule's view: a placement outside the demonstrated range may put a
                # distance out of every option's range (see "Order").
                robust = self._order_view(evidence, active)
                # Re-rank without the primitives that just ended (see "No immediate repeat") and
                # those the hand's state rules out (see "Hand state").
                excluded = self._unavailable_now()
                if excluded.any():
                    m = ev.motivation(np.where(excluded, 0.0, p_sel), active)
                    robust = np.where(excluded, 0.0, robust)
                # Still touched after the let-go's second time: the demonstrated way on (see
                # "Let go again"), started as any step is.
                row = self._next(m, robust, active, excluded) if self._again is None else self._again
                if self._startable(row, where, tags):
                    self._again = None
                    self._start(row, ee, where, gripper)
                    self.running.previous = self._last_done
                    tags.append(f"start {self.running.option_id}")
            elif pre_emptible and "preemption" in self.rules:
                r = self.running.option
                # A skill that opens the hand loses its contacts by its own command, not by surprise.
                lost = keep < self.running.keep_at_start / self.margin and not self.running.lets_go
                if self.running.preempting and "replanning" in self.rules:
                    # Re-planning after a surprise: the situation may still be settling (the
                    # person is still holding the teabag), so a clearly better option takes over.
                    others = np.where(np.arange(len(m)) == r, -np.inf, m)
                    lost = lost or bool(np.max(others) > self.margin * m[r])
                self._streak = self._streak + 1 if lost else 0
                if self._streak >= self.patience:
                    # Where the robot is in the task is now unknown: every node is a source again
                    # (w = M mhat), the situation alone decides, until a skill completes.
                    m = ev.motivation(np.where(self._hand_rules_out() & ("hand_state" in self.rules), 0.0, p_sel))
                    alt = int(np.argmax(np.where(np.arange(len(m)) == r, -np.inf, m)))
                    if m[alt] > m[r]:
                        old = self.running.option_id
                        self._active = None
                        self._start(alt, ee, where, gripper)
                        self.running.preempting = True
                        tags.append(f"preempt {old} -> {self.running.option_id}")
                        self._streak = 0
        return m

    def sense(self, readings: Mapping[str, float], positions: Mapping[str, np.ndarray]) -> dict:
        """Evidence for the affordances: the readings (levels for loads, None where missing) and the
        distance of every entity pair that is a variable, from the tracked positions."""
        if self._pairs is None:
            names = {v.name for v in self.decider.evaluator.variables}
            ordered = [(a, b) for a in positions for b in positions if a != b]
            self._pairs = {n: rel for n, rel in named_relations(ordered, RELATIONS).items() if n in names}
            # What a skill's watch reads: the pairs' 3-D distances.
            self._pair_of = {n: (a, b) for n, (a, b, r) in self._pairs.items() if r == "distance"}
        return self.decider.evidence({**readings, **pair_values(positions, self._pairs)})

    def _filled(self, readings: Mapping[str, float], positions: Mapping[str, np.ndarray], ee: np.ndarray
                ) -> tuple[Mapping, Mapping]:
        """The readings and positions with each marker hidden for at most ``FILL_TICKS`` ticks at
        its last seen position, and its distance from the grasp point recomputed from there (as
        :func:`sim.recording.fill_gaps` fills the demo files, causally)."""
        stale = {e for e, x in positions.items() if x is None and e in self._seen and self._hidden[e] <= FILL_TICKS}
        if not stale:
            return readings, positions
        out = dict(readings)
        for e in stale:
            name = f"{e}_distance"
            if name in out and is_missing(out[name]):
                out[name] = float(distance(ee, self._seen[e]))
        return out, {**positions, **{e: self._seen[e] for e in stale}}

    def _hand_rules_out(self) -> np.ndarray:
        """Options the hand's state rules out now, shape (n_options,): with the hand commanded
        open, those that start holding something (see "Hand state")."""
        return self._holds & self._hand_open()

    def _hand_open(self) -> bool:
        """Whether the hand is commanded open (its own state: nothing the watch infers)."""
        return bool(self._x[-1] >= self._half_open)

    def _hand_empty(self) -> bool:
        """Whether the hand holds nothing: commanded open, or closed with no load on the arm (a
        person took what it held). With no weight read, its command alone says."""
        return self._hand_open() or self._loaded is False

    def _unavailable_now(self) -> np.ndarray:
        """Options that may not start after a skill completes, shape (n_options,): those of the
        primitives that just ended (see "No immediate repeat"), those the hand rules out and those
        of a loop (see "Break loops"), as far as those rules are on."""
        out = np.zeros(len(self.names), dtype=bool)
        if "hand_state" in self.rules:
            out |= self._hand_rules_out()
        if "no_repeat" in self.rules:
            out |= np.isin(self._uses, self._recent)
        if self._ruled_out and "break_loops" in self.rules:
            out |= np.isin(self._uses, list(self._ruled_out))
        return out

    def _order_view(self, evidence: Mapping, active: str | None) -> np.ndarray:
        """The order rule's action probabilities, shape (n_options,), robust to a placement outside
        the learned ranges as ``outliers`` says (see "Order")."""
        if self.outliers == "reading":
            return np.prod(self._lenient.variable_probabilities(evidence, OUTLIER), axis=1)
        held, learned, novel = self._lenient.placement_terms(evidence)
        new = OUTLIER
        if self.outliers == "successors":
            # Whether the placement is new is one question for every option: the demonstrated next
            # steps answer it, weighted by how often the demonstrations took them.
            weights = np.zeros(len(self.names))
            for r, count in self._successors.get(active, []):
                weights[r] += count
            new = novelty_posterior(held, learned, novel, OUTLIER, weights)
        return mix_placement(held, learned, novel, new)

    def _next(self, m: np.ndarray, robust: np.ndarray, active: str | None,
              excluded: np.ndarray | None = None) -> int:
        """The most motivated option, unless the successor of ``active`` in the graph of highest
        robust probability times transition count is within ``margin`` of the best's robust
        action probability: then that successor (see "Order"). With rule ``start_over`` a best that
        is no successor and that the lenient view finds ``margin`` times less probable than its own
        best gives way to the task's first step before that comparison. No option ``excluded``
        (shape (n_options,), default none) is returned while another is not: a step ruled out
        stays ruled out when nothing is motivated, too."""
        allowed = np.ones(len(m), dtype=bool) if excluded is None or excluded.all() else ~excluded
        # Nothing motivated at all (see "Order"): continue the demonstrated order or start over.
        best = self.decider.most_motivated(m)
        if not allowed[best]:
            # Nothing motivated and the first step ruled out: the least unlikely step allowed.
            best = int(np.argmax(np.where(allowed, robust, -np.inf)))
        direct = self._successors.get(active, []) if active is not None else self._first_steps
        successors = [rc for rc in direct if allowed[rc[0]]]
        if ("start_over" in self.rules and robust[best] * self.margin < np.max(robust)
                and best not in {r for r, _ in successors} and allowed[self.decider.start]):
            # The plain view leaves the demonstrated order for an option the lenient view finds
            # margin times less probable than its own best: nothing is motivated (see "Order"),
            # as when every m is exactly zero. Models learned from noisy readings leave an option
            # outside a fixed interval 1e-39, not 0, and it won over a first step that a knocked
            # teabag puts out of range.
            best = self.decider.start
        if "order" not in self.rules:
            return best

        def way_on(candidates) -> int | None:
            # The transition prior times the situation's evidence: with a sensor missing, two
            # successors can look alike (poured or not, with the weight unseen), and the step the
            # demonstrations took next decides; a reading that rules one out still does.
            if not candidates:
                return None
            nxt = max(candidates, key=lambda rc: robust[rc[0]] * rc[1])[0]
            return nxt if robust[nxt] * self.margin >= robust[best] else None

        nxt = way_on(successors)
        if nxt is None and "pass_over" in self.rules:
            # A demonstrated step that cannot run is passed over when the one after it can (see
            # "Order"): the kettle set down 2 cm off where the demonstrations put it rules out the
            # last bit of the set-down, whose anchored cup-kettle distance it misses, and the
            # release after it stays the demonstrated way on.
            # From every direct successor, a ruled-out one as well: it is the step passed over.
            nxt = way_on([rc for r, _ in direct
                          for rc in self._successors.get(self.decider.options[r], []) if allowed[rc[0]]])
        return best if nxt is None else nxt

    # ------------------------------------------------------------------ skills
    def _frame_origin(self, skill: Skill, ee_start: np.ndarray, positions) -> np.ndarray:
        frame = skill.goal.frame
        if frame == "world":
            return np.zeros(3)
        if frame == "start":
            return ee_start
        return np.asarray(positions[frame], dtype=float)

    def _held_shift(self, skill: Skill, ee: np.ndarray, positions) -> np.ndarray:
        """How far the hand's goal moves, shape (3,), so that the object it holds ends where the
        demonstrations put theirs (rule ``held_frame``, see "Held frame"): how the object sits in
        the hand now minus how it sat as the demonstrations began the skill, along the vertical.
        Zero for a goal relative to the skill's start (that start already holds the object as it
        sits) and when the fingers are not felt touching what the skill held."""
        if "held_frame" not in self.rules or skill.goal.frame == "start":
            return np.zeros(3)
        for entity, offset in skill.holds.items():
            contact = self._evidence.get(f"{entity}_contact")
            if contact is not None and contact > 0.5 and positions.get(entity) is not None:
                now = np.asarray(ee, dtype=float) - np.asarray(positions[entity], dtype=float)
                return np.array([0.0, 0.0, float(now[2] - offset[2])])
        return np.zeros(3)

    def _goal(self, skill: Skill, point: np.ndarray) -> np.ndarray:
        """The joint DMP's goal (joints and gripper) for the grasp-point goal ``point`` (3,), the
        hand turned by the running yaw (see "Grasp yaw")."""
        if self._yaw == 0.0:
            q = self.ik(point, skill.orientation, skill.rest)
        else:
            # The last joint turns the hand about its own axis, which points down: a turn of +yaw
            # about the vertical is -yaw on that joint (the rest posture only hints the IK).
            rest = np.array(skill.rest, dtype=float)
            rest[6] -= self._yaw
            q = self.ik(point, turned(skill.orientation, self._yaw), rest)
        return np.concatenate([q, [skill.gripper_command * self.scale]])

    def _turn_for(self, skill: Skill, point: np.ndarray, positions) -> float:
        """The hand's yaw for a skill starting now (see "Grasp yaw"): chosen afresh when the hand
        heads for a turnable entity to arrive open, kept by the moves on from the last one that
        begin with the hand open (the descent, the closing of the hand), the demonstrated yaw
        otherwise."""
        if "turn_grasp" not in self.rules or self.hand is None:
            return 0.0
        frame = skill.goal.frame
        if frame == "start":  # a move on from the last skill's end, the hand open as it begins
            return self._yaw if self._hand_open() else 0.0
        if positions.get(frame) is None or skill.gripper_command * self.scale < self._half_open:
            return 0.0  # the hand does not arrive open: it brings something or holds on
        return clearing_yaw(frame, point, skill.orientation, positions, self.hand)

    def _skill_of(self, row: int) -> Skill:
        action = self.decider.primitives[row]
        return self.models.skills.get(option_id(self.decider.affordance_of[row], action)) or self.models.skills[action]

    def _startable(self, row: int, where: Mapping, tags: list[str]) -> bool:
        """Whether option ``row``'s skill has somewhere to go: its goal's entity has been seen at
        least once. A marker hidden from the first tick on (motion capture drops it) leaves
        nothing to aim at; the robot waits for it, and decides again on the next tick."""
        frame = self._skill_of(row).goal.frame
        if frame in ("world", "start") or where.get(frame) is not None:
            return True
        tags.append(f"wait: {frame} not seen yet")
        return False

    def _start(self, row: int, ee: np.ndarray, positions, gripper: float | None, rise: bool = True) -> None:
        """Start option ``row``'s skill from the current state; ``gripper`` is the measured finger
        opening (a skill commanding wider lets go on purpose, see "Pre-emption"). With ``rise``,
        an open hand below the skill's line of approach rises first (see "Rise first")."""
        name, action = self.decider.affordance_of[row], self.decider.primitives[row]
        skill = self._skill_of(row)
        origin = self._frame_origin(skill, ee, positions)
        shift = self._held_shift(skill, ee, positions)
        point = np.asarray(skill.goal.goal(origin), dtype=float) + shift
        self._yaw = self._turn_for(skill, point, positions)
        prim = self.primitives[action]
        path = prim.path if self.fk is not None else None
        raised = None
        # An empty-hand move (demonstrated open from start to end): whatever the hand is commanded
        # now (closed on nothing after a snatch), it holds nothing it could knock about by rising.
        empty = min(prim.dmp.start_[-1], prim.dmp.goal_[-1]) >= self._half_open
        if rise and path is not None and "rise_first" in self.rules and empty:
            raised = rise_point(path.start_, path.goal_, np.asarray(ee, dtype=float), point)
        if raised is not None:
            # Straight up at the skill's own pace: its demonstrated speed along its path.
            length = float(np.linalg.norm(path.goal_ - path.start_))
            duration = max(0.5, skill.duration * float(raised[2] - ee[2]) / max(length, 1e-9))
            up = RunningSkill(name, action, row, skill, spring(prim.dmp), self._x, self._xd, self._goal(skill, raised),
                              np.asarray(ee, dtype=float), spring(path), self._path_v, raised, duration=duration)
            up.origin, up.fixed, up.rising = raised, True, True
            self._broken_streak = 0
            self.running = up
            return
        run = RunningSkill(name, action, row, skill, prim.dmp, self._x, self._xd, self._goal(skill, point),
                           np.asarray(ee, dtype=float), path, self._path_v, point)
        run.origin = point  # the goal point, to tell when the entity has really moved
        run.shift = shift
        run.lets_go = gripper is not None and skill.gripper_command > gripper
        if "yield" in self.rules and skill.keeps:
            run.watch = Watch(skill.keeps, self._pair_of, positions, ee, self.models.agents)
        self._broken_streak = 0
        self.running = run

    def _let_go_again(self, run: RunningSkill, ee: np.ndarray) -> None:
        """Let go once more (rule ``let_go_again``): ``run`` is the let-go that completed with what
        it let go of still touched. The open hand makes the let-go's demonstrated movement again
        from where it is (the kettle's release goes down 9 mm as it opens), at the skill's pace: a
        finger caught on the edge of what it let go of slides off it."""
        prim = self.primitives[run.primitive]
        shown = 0.0 if prim.path is None else prim.path.goal_ - prim.path.start_
        point = np.asarray(ee, dtype=float) + shown
        path = spring(prim.path) if prim.path is not None and self.fk is not None else None
        redo = RunningSkill(run.affordance, run.primitive, run.option, run.skill, spring(prim.dmp), self._x,
                            self._xd, self._goal(run.skill, point), np.asarray(ee, dtype=float), path,
                            self._path_v, point, duration=run.duration)
        redo.origin, redo.fixed, redo.again, redo.previous = point, True, True, run.previous
        self._broken_streak = 0
        self.running = redo

    def _retreat(self, ee: np.ndarray, positions) -> None:
        """Yield the running skill (see "Yield"): go back to where it started, as fast as the skill
        came (half its duration at least). Where it started is where the skill before it ended,
        recomputed from the entities now when that skill's goal hangs on one (directly or through
        the skills before it: it follows a cup carried away), else the recorded start."""
        run = self.running
        prev = run.previous
        # What the robot holds now cannot be followed: it moves with the hand (a goal on the kettle
        # the robot carries would run ahead of the arm); its skill's last goal stands instead.
        carried = run.watch.carried(positions, ee)
        floor = float(ee[2])
        point = None if prev is None else self._chain_end(prev, positions, carried, floor)
        fixed = point is None
        if not fixed:
            skill, goal = prev.skill, self._goal(prev.skill, point)
        else:
            skill, point, goal = run.skill, run.start_ee, run.stepper.start
        prim = self.primitives[run.primitive]
        path = spring(prim.path) if prim.path is not None and self.fk is not None else None
        back = RunningSkill(run.affordance, run.primitive, run.option, skill, spring(prim.dmp), self._x, self._xd,
                            goal, np.asarray(ee, dtype=float), path, self._path_v, point,
                            duration=max(run.stepper.t, 0.5 * run.duration))
        back.origin, back.previous, back.retreat, back.watch = point, prev, True, run.watch
        back.fixed, back.carried, back.floor = fixed, carried, floor
        self.running = back

    def _chain_end(self, run: RunningSkill, positions, carried: set[str], floor: float = -np.inf
                   ) -> np.ndarray | None:
        """Where ``run``'s goal is now, shape (3,): on its entity, or, for a goal relative to its
        start, relative to where the skill before it ends now; None when the chain reaches no
        entity (a world goal, or a start with no skill before it).

        A goal on an entity the robot holds (``carried``) is not followed (it moves with the hand,
        and a retreat after it would run after itself): that skill's last goal stands, and the
        point is not lower than ``floor``, the hand's height when it yielded. Going back there would
        set the load down where it was picked up, or press the empty hand onto the table next to
        what the person has just put there: a retreat backs off, it does not descend. An open
        hand never goes below ``floor`` either: its chain may end on an object it does not hold
        (the grasp of a teabag the person took and put back), and going down to it the hand
        pushes the object along the table with the goal following it. Nor does a closed hand the
        arm feels no load in (a snatch took the teabag: closed on nothing it went down to the
        teabag the person put down and pushed it towards the robot's base). A loaded hand may go
        back down (from the pour to where it began).
        """
        point, _ = self._chain(run, positions, carried, floor)
        # The hand's own state and load say it is empty; what it holds by the watch's reckoning
        # (``carried``) can miss a load held off its grasp point.
        if point is not None and self._hand_empty() and point[2] < floor:
            point = np.array([point[0], point[1], floor])
        return point

    def _chain(self, run: RunningSkill, positions, carried: set[str], floor: float) -> tuple[np.ndarray | None, bool]:
        """:meth:`_chain_end`'s point, and whether the chain hangs on the robot's load (then every
        point along it keeps to the floor)."""
        frame = run.skill.goal.frame
        if frame == "world":
            return None, False
        if frame in carried:
            return np.array([run.origin[0], run.origin[1], max(float(run.origin[2]), floor)]), True
        if frame == "start":
            if run.previous is None:
                return None, False
            start, on_load = self._chain(run.previous, positions, carried, floor)
            if start is None:
                return None, on_load
            point = np.asarray(run.skill.goal.goal(start), dtype=float)
            if on_load:
                point[2] = max(float(point[2]), floor)
            return point, on_load
        origin = positions.get(frame)
        if origin is None:
            return None, False
        return np.asarray(run.skill.goal.goal(np.asarray(origin, dtype=float)), dtype=float), False

    def _follow_path(self, run: RunningSkill) -> np.ndarray | None:
        """Joints that put the grasp point on ``run``'s task-space path, in the posture and hand
        orientation of its joint DMP (see "Motion"); None for a skill without a path."""
        if run.path is None:
            self._path_v = None
            return None
        for _ in range(SUBSTEPS):
            position, self._path_v, _ = run.path.step(DT / SUBSTEPS)
        posture = self._x[:7]
        return np.asarray(self.ik(position, self.fk(posture)[1], posture), dtype=float)

    def _update_goal(self, positions) -> None:
        run = self.running
        if run.fixed:
            return
        if run.retreat:
            point = self._chain_end(run.previous, positions, run.carried, run.floor)
        elif run.skill.goal.frame in ("world", "start"):
            return
        else:
            point = np.asarray(run.skill.goal.goal(self._frame_origin(run.skill, run.start_ee, positions)),
                               dtype=float) + run.shift
        # Re-solve the IK only when the goal has really moved (tracking jitter must not shake it).
        if point is not None and np.linalg.norm(point - run.origin) > 0.003:
            run.origin = point
            run.stepper.goal_target = self._goal(run.skill, point)
            if run.path is not None:
                run.path.goal_target = point


def _known(option: str, names: Sequence[str]) -> str:
    if option not in names:
        raise ValueError(f"plan: unknown option {option!r} (the models have {len(names)} options)")
    return option


def feels_load(evidence: Mapping) -> bool | None:
    """Whether any entity's weight reading is above its lowest level (the arm carries it); None
    when no weight is read (limited perception, a dropout)."""
    levels = [v for name, v in evidence.items() if name.endswith("_weight") and v is not None]
    return None if not levels else any(v > 0 for v in levels)

