"""The agent's switchable options on top of the paper's choice (the afforded option of highest
motivation m): the decision rules and the order view's outlier modes, by name (docs/design.md,
"Skill inference"; :class:`skilligent.agent.Agent` documents each)."""
from __future__ import annotations

from typing import Iterable

# Each rule switchable; docs/results.md has the ablation that decides which are on by default.
RULES = ("order", "no_repeat", "hand_state", "preemption", "replanning", "yield", "turn_grasp", "rise_first",
         "calibrated", "recognise", "held_frame", "fill_gaps", "start_over", "pass_over", "break_loops", "first_step",
         "let_go_again")
# On by default: the rules the ablation showed earning their place (docs/results.md, "Decision rules").
DEFAULT_RULES = ("order", "no_repeat", "hand_state", "yield", "turn_grasp", "rise_first", "recognise", "held_frame",
                 "fill_gaps", "start_over", "pass_over", "break_loops", "first_step")
# The order view's distances outside an option's learned ranges: one event per placement; one
# event judged by the next steps; one per reading (Agent, "Order").
OUTLIER_MODES = ("placement", "successors", "reading")
DEFAULT_OUTLIERS = "successors"  # chosen on development seeds 6 and 7 (docs/design.md)


def rule_set(rules: Iterable[str]) -> tuple[str, ...]:
    """``rules`` checked against ``RULES`` and in ``RULES``' order (so results name them alike)."""
    unknown = sorted(set(rules) - set(RULES))
    if unknown:
        raise ValueError(f"unknown rules {unknown}; known: {' '.join(RULES)}")
    return tuple(r for r in RULES if r in set(rules))
