import pytest

from skilligent.loops import repeating_cycle


def test_a_cycle_repeated_three_times_at_the_end_is_a_loop():
    assert repeating_cycle(list("xyabcabcabc")) == ("a", "b", "c")
    assert repeating_cycle(["m00", "m01"] * 3) == ("m00", "m01")
    assert repeating_cycle(list("aaa")) == ("a",)


def test_twice_or_broken_up_is_not_a_loop():
    assert repeating_cycle(list("abcabc")) is None  # the teabag fetched a second time
    assert repeating_cycle(list("abcabcabd")) is None
    assert repeating_cycle(list("abcdefg")) is None
    assert repeating_cycle([]) is None
    assert repeating_cycle(list("abab"), times=2) == ("a", "b")
    with pytest.raises(ValueError, match="times"):
        repeating_cycle(list("aa"), times=1)
