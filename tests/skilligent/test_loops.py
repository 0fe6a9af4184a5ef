import pytest

from skilligent.loops import stalled_rounds


def test_a_primitive_completed_three_times_with_nothing_new_between_closes_a_loop():
    assert stalled_rounds(list("xyabcabcabc")) == ("a", "b", "c")
    assert stalled_rounds(["m00", "m01"] * 3) == ("m00", "m01")
    assert stalled_rounds(list("aaa")) == ("a",)
    # Rounds that skip a step (a sibling option ran in its place, or nothing) are still no progress.
    assert stalled_rounds(list("xabcbcabc")) == ("b", "c", "a")


def test_twice_or_with_progress_between_is_not_a_loop():
    assert stalled_rounds(list("abcabc")) is None  # the teabag fetched a second time
    assert stalled_rounds(list("abcabcabd")) is None
    assert stalled_rounds(list("abcdefg")) is None
    assert stalled_rounds(list("abcadcaec")) is None  # something new in every round
    assert stalled_rounds([]) is None
    assert stalled_rounds(list("abab"), times=2) == ("a", "b")
    with pytest.raises(ValueError, match="times"):
        stalled_rounds(list("aa"), times=1)
