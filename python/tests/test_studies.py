"""The studies from Python return plain data and numpy arrays, and agree with the CLI's CSVs."""

import numpy as np

import pickingdk


def test_dataset_evaluation_and_sweep(demo_archive, tmp_path):
    out = tmp_path / "dataset"
    made = pickingdk.studies.dataset(demo_archive, out, frames=2, seed=11, parts_min=3,
                                     parts_max=5, resolution_scale=0.25)
    assert list(made["image"]) == [0, 1]
    assert all(3 <= n <= 5 for n in made["part_count"])
    assert made["objects"] == int(made["annotated"].sum())
    frame = pickingdk.load_bop_frame(out, 1)
    assert len(frame.ground_truth) == made["part_count"][1]

    params = {"position_noise": 3, "rotation_noise": 2, "miss_rate": 0.2,
              "false_detections": 1, "seed": 4}
    report = pickingdk.studies.evaluate(out, plugin="VirtualLocalization",
                                        archive=demo_archive, params=params)
    frames = report["frames"]
    assert isinstance(frames["tp"], np.ndarray) and frames["tp"].shape == (2,)
    totals = report["totals"]
    assert totals["tp"] == frames["tp"].sum() and totals["fp"] == frames["fp"].sum()
    assert report["csv"].startswith("scene,image,parts")

    sweep = pickingdk.studies.sweep(out, "VirtualLocalization", "position_noise", 0, 20, 10,
                                    params={"false_detections": 0.5, "seed": 2})
    assert list(sweep["value"]) == [0, 10, 20]
    assert sweep["unit"] == "mm"
    assert sweep["recall"][0] >= sweep["recall"][-1]
    assert sweep["csv"].splitlines()[0].startswith("position_noise,")


def test_the_same_seeds_give_the_clis_reference_figures(demo_archive, tmp_path):
    """The references of tests/cli/studies_golden were made by `pdk` with these arguments."""
    golden = __import__("pathlib").Path(__file__).parents[2] / "tests/cli/studies_golden"
    out = tmp_path / "dataset"
    pickingdk.studies.dataset(demo_archive, out, frames=2, seed=11, parts_min=3, parts_max=5,
                              resolution_scale=0.25)
    report = pickingdk.studies.evaluate(out, plugin="VirtualLocalization", archive=demo_archive,
                                        params={"position_noise": 3, "rotation_noise": 2,
                                                "miss_rate": 0.2, "false_detections": 1,
                                                "seed": 4})

    def without_last(text, n):
        return [",".join(line.split(",")[:-n]) for line in text.splitlines()]

    assert without_last(report["csv"], 1) == without_last((golden / "eval.csv").read_text(), 1)


def test_reach(demo_archive):
    result = pickingdk.studies.reach(demo_archive, samples=4, seed=5,
                                     planner="JointInterpolationPlanner")
    assert result["planner"] == "JointInterpolationPlanner"
    assert len(result["scenarios"]) == 4
    for s in result["scenarios"]:
        assert s["position"].shape == (4, 3) and s["position"].dtype == np.float64
        assert s["tilt_deg"].shape == (4,) and np.all(s["tilt_deg"] <= 30 + 1e-9)
        assert sum(s["counts"].values()) == 4
        assert len(s["outcome"]) == 4
    assert "floor, straight tool" in result["table"]


def test_study_errors_are_typed(demo_archive, tmp_path):
    import pytest
    with pytest.raises(pickingdk.NotFoundError):
        pickingdk.studies.evaluate(tmp_path / "none", plugin="VirtualLocalization")
    with pytest.raises(pickingdk.InvalidParameterError):
        pickingdk.studies.dataset(demo_archive, tmp_path / "d", frames=1, parts_min=5, parts_max=3)
    with pytest.raises(pickingdk.NotFoundError):
        pickingdk.studies.reach(demo_archive, samples=1, planner="NoSuchPlanner")


def test_a_folder_as_scenario_file_is_refused(demo_archive, tmp_path):
    import pytest
    with pytest.raises(pickingdk.InvalidInputError, match="is a folder"):
        pickingdk.studies.reach(demo_archive, samples=1, scenarios=tmp_path)
