"""Bundles: files as bytes that travel to workers and are written back out, checked by digest."""
import pytest

from modelio.bundle import forget, pack, read_tree, unpack, write_tree


def make_tree(root):
    (root / "sub").mkdir(parents=True)
    (root / "a.yaml").write_text("a: 1\n")
    (root / "sub" / "b.csv").write_bytes(b"t\n0.0\n")
    return root


def test_a_bundle_unpacks_to_the_same_files(tmp_path):
    folder = make_tree(tmp_path / "models")
    single = tmp_path / "scenario.yaml"
    single.write_text("name: x\n")
    bundle = pack([folder, single, folder])  # a path given twice is packed once
    assert set(bundle["roots"]) == {str(folder), str(single)}
    where = unpack(bundle)
    assert read_tree(where[str(folder)]) == read_tree(folder)
    assert open(where[str(single)]).read() == "name: x\n" and where[str(single)].endswith("scenario.yaml")
    assert unpack(bundle) == where  # once per machine
    forget(bundle)
    assert unpack(bundle) == where and read_tree(where[str(folder)]) == read_tree(folder)  # written again
    forget(bundle)


def test_the_digest_follows_the_bytes(tmp_path):
    folder = make_tree(tmp_path / "m")
    first = pack([folder])
    assert pack([folder])["digest"] == first["digest"]
    (folder / "a.yaml").write_text("a: 2\n")
    assert pack([folder])["digest"] != first["digest"]
    damaged = {**first, "files": {**first["files"], "0/a.yaml": b"a: 3\n"}}
    with pytest.raises(ValueError, match="digest"):
        unpack(damaged)


def test_a_bundled_path_cannot_leave_its_folder(tmp_path):
    with pytest.raises(ValueError, match="inside"):
        write_tree(tmp_path / "x", {"../evil.txt": b"x"})
    assert not (tmp_path / "evil.txt").exists()


def test_unpacking_into_a_given_folder(tmp_path):
    folder = make_tree(tmp_path / "m")
    where = unpack(pack([folder]), tmp_path / "out")
    assert read_tree(where[str(folder)]) == read_tree(folder) and where[str(folder)].startswith(str(tmp_path / "out"))
