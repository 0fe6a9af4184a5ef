import numpy as np

from sim.placements import FOOTPRINT, GAP, RANGES, WIDE, apart, make_placements


def _inside(p, widen):
    return all(lo - widen * (hi - lo) - 1e-12 <= x <= hi + widen * (hi - lo) + 1e-12
               for e, ranges in RANGES.items() for x, (lo, hi) in zip(getattr(p, e), ranges))


def test_placements_are_seeded_inside_their_ranges_and_apart():
    a, b = make_placements(200, 3), make_placements(200, 3, WIDE)
    assert a == make_placements(200, 3) and a != make_placements(200, 4)
    assert all(_inside(p, 0.0) for p in a) and all(_inside(p, WIDE) for p in b)
    assert not all(_inside(p, 0.0) for p in b)  # wide reaches past the demonstrated ranges
    assert all(apart(p.as_dict()) for p in a + b)


def test_apart_refuses_overlapping_objects():
    pos = {"teabag": (0.5, -0.1), "cup": (0.5, 0.0), "kettle": (0.46, 0.25)}
    assert apart(pos)
    close = FOOTPRINT["teabag"] + FOOTPRINT["cup"] + GAP / 2
    assert not apart({**pos, "teabag": (0.5, -close)})
    assert np.isfinite(list(FOOTPRINT.values())).all()
