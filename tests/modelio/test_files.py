import os

import pytest

from modelio import Fields, ModelFileError, atomic_write_text, read_mapping, write_mapping


def test_atomic_write_keeps_old_file_when_writing_fails(tmp_path, monkeypatch):
    path = tmp_path / "model.yaml"
    write_mapping(path, {"a": 1})

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError):
        write_mapping(path, {"a": 2})
    monkeypatch.undo()
    assert read_mapping(path) == {"a": 1}
    assert [p.name for p in tmp_path.iterdir()] == ["model.yaml"]  # no temporary left behind


def test_atomic_write_text_creates_folders(tmp_path):
    atomic_write_text(tmp_path / "a" / "b.txt", "hello")
    assert (tmp_path / "a" / "b.txt").read_text() == "hello"


def test_read_mapping_errors_name_the_file(tmp_path):
    with pytest.raises(ModelFileError, match="cannot read"):
        read_mapping(tmp_path / "missing.yaml")
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    with pytest.raises(ModelFileError, match="mapping"):
        read_mapping(tmp_path / "list.yaml")
    (tmp_path / "bad.json").write_text("{nope")
    with pytest.raises(ModelFileError, match="JSON"):
        read_mapping(tmp_path / "bad.json")


def test_fields_validate_types_and_name_the_field():
    f = Fields({"a": {"b": [1, 2, "x"], "n": True, "p": -1.0, "s": "q"}}, "m.yaml")
    sub = f.sub("a")
    with pytest.raises(ModelFileError, match=r"m.yaml, field 'a.b'"):
        sub.array("b")
    with pytest.raises(ModelFileError, match="a.n"):
        sub.number("n")
    with pytest.raises(ModelFileError, match="positive"):
        sub.number("p", positive=True)
    with pytest.raises(ModelFileError, match="one of"):
        sub.string("s", choices=("r",))
    with pytest.raises(ModelFileError, match="a.missing.*missing"):
        sub.raw("missing")
    assert sub.number("p") == -1.0


def test_read_fields_checks_the_format(tmp_path):
    from modelio import read_fields

    write_mapping(tmp_path / "m.yaml", {"format": "thing/1", "x": 1})
    assert read_fields(tmp_path / "m.yaml", "thing/1").integer("x") == 1
    with pytest.raises(ModelFileError, match=r"m.yaml, field 'format': expected 'thing/2', got 'thing/1'"):
        read_fields(tmp_path / "m.yaml", "thing/2")


def test_written_files_are_readable_like_any_other(tmp_path):
    from modelio.files import default_mode

    old = os.umask(0o022)
    try:
        atomic_write_text(tmp_path / "a.yaml", "x: 1\n")
        assert (tmp_path / "a.yaml").stat().st_mode & 0o777 == 0o644 == default_mode()
        assert default_mode(directory=True) == 0o755
    finally:
        os.umask(old)


def test_an_array_with_true_in_it_is_refused_not_read_as_one():
    # Found by the fuzzed DMP files: weights [.., true, ..] loaded as 1.0.
    import pytest

    from modelio import Fields, ModelFileError

    with pytest.raises(ModelFileError, match="weights.*true/false"):
        Fields({"weights": [[0.5, True]]}, "m.yaml").array("weights", (None, None))
    assert Fields({"weights": [[0.5, 1]]}, "m.yaml").array("weights").tolist() == [[0.5, 1.0]]
