"""Which option of a primitive a completed skill turned out to be (the agent's rule ``recognise``)."""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from affordance.effects import fits_patterns
from affordance.inference import cluster_effect


class Recognition:
    """Which option of a primitive a completed skill turned out to be (rule ``recognise``).

    Sibling options of one primitive are the effect clusters its demonstrations fell into (the
    grasp of the kettle that the load cell felt at once, and the one it did not). The skill started
    is the sibling the situation made most motivated; the one that happened is the sibling whose
    effect pattern the transition from the skill's start to its end shows on ``variables``, read
    as the training tuples were clustered (a missing reading fits any sign). MVP and the order
    rule then go on from the node the robot is really at. The agent passes the discrete variables,
    contact and load: what the robot holds. Distances change along any motion, and siblings that
    differ only in one (the person's hand a little nearer at the end) are not different outcomes.
    """

    def __init__(self, affordances, options, variables: Sequence[str]):
        self.variables = list(variables)
        n, V = len(options), len(self.variables)
        self.patterns = np.zeros((n, V), dtype=int)
        self.known = np.zeros(n, dtype=bool)  # whether the option's cluster says its pattern (a hand-written one may not)
        self.bands = np.zeros((n, V))
        self.count = np.zeros(n)
        self.action = np.array([action for _, action in options], dtype=object)
        for row, (i, action) in enumerate(options):
            aff = affordances[i]
            effect = cluster_effect(aff)
            if effect is not None:
                names = [v.name for v in aff.variables]
                cols = [names.index(name) for name in self.variables]
                self.patterns[row], self.bands[row] = effect[0][cols], effect[1][cols]
                self.known[row] = True
            self.count[row] = aff.cluster.get("primitives", {}).get(action, aff.cluster.get("count", 0))

    def vector(self, evidence: Mapping) -> np.ndarray:
        """The evidence as readings in variable order, NaN where missing, shape (n_variables,)."""
        return np.array([np.nan if evidence.get(name) is None else float(evidence[name]) for name in self.variables])

    def happened(self, started: int, pre: Mapping, post: Mapping) -> int:
        """The row of the option that happened: ``started`` if its pattern fits the transition (or
        no sibling's does), else the most demonstrated sibling whose pattern fits."""
        rows = np.flatnonzero(self.action == self.action[started])
        fits = fits_patterns(self.patterns[rows], self.bands[rows], self.vector(pre), self.vector(post)) & self.known[rows]
        if not fits.any() or fits[np.flatnonzero(rows == started)[0]]:
            return started
        return int(rows[np.argmax(np.where(fits, self.count[rows], -1.0))])
