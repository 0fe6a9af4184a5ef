"""The order a demonstration touches the entities in, read from its contact columns."""
import numpy as np

from skilligent.step_order import order_groups, touch_order


class _Demo:
    """What touch_order reads of a demo file: its columns and their readings."""

    def __init__(self, spans: dict, flicker: dict | None = None, n: int = 500):
        self.t = np.arange(n) / 25.0
        self.columns = [{"name": f"{e}_contact", "entity": e, "kind": "discrete"} for e in spans]
        self.columns.append({"name": "cup_distance", "entity": "cup", "kind": "continuous"})
        self._data = {}
        for e, (a, b) in spans.items():
            x = np.zeros(n)
            x[a:b] = 1.0
            for tick in (flicker or {}).get(e, []):
                x[tick] = 1.0
            self._data[f"{e}_contact"] = x
        self._data["cup_distance"] = np.full(n, 0.3)

    def column(self, name):
        return self._data[name]


TEABAG_FIRST = {"teabag": (50, 120), "kettle": (150, 300), "cup": (350, 420), "hand": (0, 0)}
WATER_FIRST = {"teabag": (220, 290), "kettle": (30, 180), "cup": (350, 420), "hand": (0, 0)}


def test_the_touch_order_is_by_each_contacts_median_time_and_ignores_a_flicker():
    assert touch_order(_Demo(TEABAG_FIRST)) == ("teabag", "kettle", "cup")
    assert touch_order(_Demo(WATER_FIRST)) == ("kettle", "teabag", "cup")
    # A tick of contact at the threshold long before the grasp moves no median past another's.
    assert touch_order(_Demo(WATER_FIRST, flicker={"teabag": [5]})) == ("kettle", "teabag", "cup")


def test_missing_contact_readings_are_no_contact():
    demo = _Demo(TEABAG_FIRST)
    demo._data["teabag_contact"][:40] = np.nan
    assert touch_order(demo) == ("teabag", "kettle", "cup")


def test_two_orders_give_two_groups_and_a_rare_one_none():
    demos = [_Demo(TEABAG_FIRST), _Demo(WATER_FIRST)] * 3 + [_Demo({"kettle": (30, 180), "cup": (350, 420)})]
    groups = order_groups(demos)
    assert groups.tolist() == [0, 1, 0, 1, 0, 1, -1]


def test_one_order_is_one_group_and_a_rare_one_none():
    assert order_groups([_Demo(TEABAG_FIRST)] * 5 + [_Demo(WATER_FIRST)] * 2).tolist() == [0] * 5 + [-1] * 2


def test_no_order_shared_by_enough_demos_or_no_contact_gives_no_groups():
    assert order_groups([_Demo(TEABAG_FIRST)] * 2 + [_Demo(WATER_FIRST)] * 2) is None
    assert order_groups([_Demo({})] * 5) is None


def test_a_states_error_rate_is_the_share_of_its_ticks_that_flicker():
    from skilligent.pipeline import ERROR_FLOOR, state_error_rates

    rng = np.random.default_rng(0)
    held = np.ones(20000)
    held[rng.uniform(size=held.size) < 0.2] = 0  # the light load read as nothing on a fifth of the ticks
    rest = np.zeros(20000)
    e0, e1 = state_error_rates([np.concatenate([rest, held])], (0, 1))
    assert e0 < 0.05  # nothing held is read right (two misreads in a row pass for it now and then)
    assert 0.18 < e1 < 0.22  # of the ticks between two that read 1, a fifth read 0
    assert state_error_rates([np.zeros(50), np.ones(50)], (0, 1)) == (ERROR_FLOOR, ERROR_FLOOR)
