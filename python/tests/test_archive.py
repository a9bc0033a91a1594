"""Archives from Python: read and edit the cell and pipeline as dicts, validate, save."""

import pytest

import pickingdk


def test_an_archive_edited_and_saved_round_trips(demo_archive, tmp_path):
    archive = pickingdk.open_archive(demo_archive)
    cell = archive.cell
    pipeline = archive.pipeline
    assert cell["part"]["mesh"] and pipeline["services"]["localization"]["plugin"]

    cell["name"] = "edited from Python"
    cell["bin"]["inner_size"][2] += 0.01
    archive.cell = cell
    pipeline["services"]["localization"]["params"] = {"passes": 2}
    pipeline["cycle"]["seed"] = 42
    archive.pipeline = pipeline
    assert archive.validate() == []

    target = tmp_path / "edited.pdk"
    archive.save(target)
    assert archive.file == target
    reopened = pickingdk.open_archive(target)
    assert reopened.cell["name"] == "edited from Python"
    assert reopened.cell["bin"]["inner_size"][2] == pytest.approx(cell["bin"]["inner_size"][2])
    assert reopened.pipeline["services"]["localization"]["params"] == {"passes": 2}
    assert reopened.pipeline["cycle"]["seed"] == 42
    assert set(reopened.manifest["entries"]) == set(archive.manifest["entries"]) | set()
    assert "pickingdk" in reopened.manifest["creator"]
    assert (reopened.data_dir / cell["part"]["mesh"]).is_file()


def test_saving_over_an_archive_replaces_it_whole(demo_archive, tmp_path):
    target = tmp_path / "copy.pdk"
    archive = pickingdk.open_archive(demo_archive)
    archive.save(target)
    cell = archive.cell
    cell["name"] = "second save"
    archive.cell = cell
    archive.save()  # where it was saved last
    assert pickingdk.open_archive(target).cell["name"] == "second save"
    assert [p.name for p in tmp_path.iterdir()] == ["copy.pdk"]  # no temporary file left


def test_validation_problems_come_with_their_paths(demo_archive):
    archive = pickingdk.open_archive(demo_archive)
    pipeline = archive.pipeline
    pipeline["services"]["localization"]["params"] = {"no_such_parameter": 1}
    pipeline["services"]["grasping"]["plugin"] = "NoSuchGrasping"
    archive.pipeline = pipeline
    problems = dict(archive.validate())
    assert "services.localization.params.no_such_parameter" in problems
    assert "services.grasping.plugin" in problems
    assert "NoSuchGrasping" in problems["services.grasping.plugin"]


def test_a_malformed_cell_is_refused_on_assignment(demo_archive):
    archive = pickingdk.open_archive(demo_archive)
    cell = archive.cell
    cell["bin"] = "not an object"
    with pytest.raises(pickingdk.Error) as caught:
        archive.cell = cell
    assert "bin" in caught.value.message
    assert archive.cell["bin"] != "not an object"  # left as it was


def test_a_failed_save_leaves_the_existing_archive_untouched(demo_archive, tmp_path):
    target = tmp_path / "copy.pdk"
    archive = pickingdk.open_archive(demo_archive)
    archive.save(target)
    before = target.read_bytes()
    cell = archive.cell
    cell["name"] = "never saved"
    archive.cell = cell
    (archive.data_dir / cell["part"]["mesh"]).unlink()  # a file the archive needs is gone
    with pytest.raises(pickingdk.Error) as caught:
        archive.save(target)
    assert cell["part"]["mesh"].split("/")[-1] in caught.value.message
    assert target.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["copy.pdk"]
