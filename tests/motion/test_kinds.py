"""Demonstrations of one task in two orders: kinds found from the data, primitives shared."""
import numpy as np
import pytest

from motion.kinds import misfits
from motion.library import MotionLibrary
from motion.synthetic import motion_sequence, task_demonstrations


def _two_orders(n_per_order=6, seed=0):
    """Blocks A and B of three motions each, each starting and ending at home, in the order A B
    or B A; returns demos, their true order (evaluation only) and the motions' ground truth."""
    rng = np.random.default_rng(seed)
    home = rng.uniform(-1, 1, 7)
    a = home + np.cumsum(rng.normal(0, 0.35, (2, 7)), axis=0)
    b = home + np.cumsum(rng.normal(0, 0.35, (2, 7)), axis=0)
    dur = rng.uniform(0.8, 1.3, 3)
    demos, orders = [], []
    for k in range(2 * n_per_order):
        order = k % 2
        first, second = (a, b) if order == 0 else (b, a)
        via = np.vstack([home, first, home, second, home]) + rng.normal(0, 0.02, (7, 7))
        d = np.concatenate([dur, dur]) * rng.uniform(0.85, 1.15, 6)
        t, X, _ = motion_sequence(via_points=via, durations=d, noise=0.003, seed=int(rng.integers(2**31)))
        demos.append((t, X))
        orders.append(order)
    return demos, np.array(orders)


@pytest.fixture(scope="module")
def two_orders():
    demos, orders = _two_orders()
    return demos, orders, MotionLibrary().fit(demos)


def test_demos_in_another_order_become_a_kind_of_their_own(two_orders):
    demos, orders, lib = two_orders
    assert len(lib.kinds_) == 2
    kinds = lib.kind_of_demo_
    # The kinds are the orders (up to naming), found without the labels.
    assert np.array_equal(kinds == kinds[0], orders == orders[0])


def test_the_same_motion_is_one_primitive_in_both_orders(two_orders):
    demos, orders, lib = two_orders
    first, second = lib.kinds_
    shared = set(first) & set(second)
    # Most motions are shared between the orders; every primitive occurs in some kind.
    assert len(shared) >= len(first) // 2, (first, second)
    assert set(first) | set(second) == set(range(len(lib.primitives_)))
    # A shared primitive sits at different places in the two orders' label sequences.
    assert any(first.index(p) != second.index(p) for p in shared)
    for k, labels in enumerate(lib.labels_):
        assert list(labels) == lib.kinds_[lib.kind_of_demo_[k]]


def test_one_order_gives_one_kind_and_the_aligned_labelling():
    demos, _ = task_demonstrations(n_demos=6, seed=1)
    kinds = MotionLibrary().fit(demos)
    align = MotionLibrary(labelling="align").fit(demos)
    assert len(kinds.kinds_) == 1
    assert all(np.array_equal(a, b) for a, b in zip(kinds.segments_, align.segments_))
    assert [kinds.segment_names(k) for k in range(6)] == [align.segment_names(k) for k in range(6)]


def test_a_loaded_library_finds_a_new_demo_s_kind(two_orders, tmp_path):
    from motion.library_file import load_library, save_library

    demos, orders, lib = two_orders
    save_library(tmp_path / "lib", lib)
    loaded = load_library(tmp_path / "lib")
    assert loaded.kinds_ == lib.kinds_
    new, new_orders = _two_orders(n_per_order=1, seed=7)
    for (t, X), order in zip(new, new_orders):
        segs, labels = loaded.segment_like(t, X)
        segs2, labels2 = lib.segment_like(t, X)
        assert np.array_equal(segs, segs2) and list(labels) == list(labels2)
    # A training demo is segmented as in training.
    segs, labels = loaded.segment_like(*demos[1])
    assert np.array_equal(segs, lib.segments_[1]) and list(labels) == list(lib.labels_[1])


def test_misfits_need_a_real_split():
    rng = np.random.default_rng(0)
    one = rng.lognormal(0.0, 0.1, 40)
    assert not misfits(one).any()
    two = np.concatenate([one, rng.lognormal(1.5, 0.1, 10)])
    assert np.array_equal(misfits(two), np.r_[np.zeros(40, bool), np.ones(10, bool)])
    assert not misfits(two[:5]).any()  # too few to tell


def test_a_continuum_of_costs_is_one_kind():
    """The costs of one order spread with the placement; BIC alone would split them."""
    costs = np.exp(np.linspace(np.log(0.16), np.log(0.39), 49))
    assert not misfits(costs).any()


def test_given_groups_are_the_kinds_and_keep_their_demos():
    """Groups the caller knows (skilligent.step_order: what a demo touches first) are the kinds,
    each group's demos aligned to its own kind."""
    demos, orders = _two_orders(seed=3)
    lib = MotionLibrary().fit(demos, groups=orders)
    assert len(lib.kinds_) == 2
    assert np.array_equal(lib.kind_of_demo_, orders if orders[0] == 0 else 1 - orders)
    for k, labels in enumerate(lib.labels_):
        assert list(labels) == lib.kinds_[lib.kind_of_demo_[k]]


def test_given_groups_the_costs_seek_no_other_kind(two_orders):
    """Told that every demo is of one order, the library makes one kind, though the costs alone
    find two here (the fixture): the costs also split one order by placement."""
    demos, orders, lib = two_orders
    assert len(lib.kinds_) == 2
    one = MotionLibrary().fit(demos, groups=np.zeros(len(demos), dtype=int))
    assert len(one.kinds_) == 1 and set(one.kind_of_demo_) == {0}
    assert one.representative_ == lib.representative_
    # Groups of which none has three demos say nothing: the costs search as without them.
    unknown = MotionLibrary().fit(demos, groups=np.full(len(demos), -1))
    assert unknown.kinds_ == lib.kinds_


def test_a_demo_of_no_group_goes_to_the_kind_it_fits_best():
    demos, orders = _two_orders(seed=3)
    groups = orders.copy()
    groups[[1, 3]] = -1  # two demos of the second order, of no known group
    lib = MotionLibrary().fit(demos, groups=groups)
    assert len(lib.kinds_) == 2
    assert np.array_equal(lib.kind_of_demo_ == lib.kind_of_demo_[0], orders == orders[0])


def test_groups_must_give_one_group_per_demo():
    demos, orders = _two_orders(n_per_order=3)
    with pytest.raises(ValueError, match="one group per demo"):
        MotionLibrary().fit(demos, groups=orders[:-1])
