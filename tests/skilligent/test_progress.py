"""Progress: a tqdm bar on a terminal, plain lines elsewhere, nothing when quiet."""
import io

from skilligent.progress import Progress


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_lines_when_not_a_terminal_at_most_every_period_and_at_the_end():
    out = io.StringIO()
    p = Progress("episodes", stream=out, every=3600)
    for done in range(1, 11):
        p(done, 10)
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and "\r" not in out.getvalue()  # the first and the end, nothing between
    assert lines[0].startswith("1/10 episodes") and "left" in lines[0]
    assert lines[-1].startswith("10/10 episodes") and lines[-1].endswith("done")
    out = io.StringIO()
    p = Progress("episodes", stream=out, every=0)
    p(3, 10)
    assert out.getvalue().startswith("3/10 episodes") and "left" in out.getvalue()


def test_a_bar_on_a_terminal_and_silence_when_quiet():
    out = Terminal()
    p = Progress("episodes", stream=out)
    for done in range(1, 5):
        p(done, 4)
    assert "4/4" in out.getvalue() and "\r" in out.getvalue()
    quiet = Terminal()
    q = Progress("episodes", quiet=True, stream=quiet)
    q(1, 4), q(4, 4)
    assert quiet.getvalue() == ""


def test_the_line_tells_rate_and_time_left():
    assert Progress("demos").line(30, 120, 60.0) == "30/120 demos, 30.0 per min, 60 s so far, 3 min left"
