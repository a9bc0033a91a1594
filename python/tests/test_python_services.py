"""A Localization written in Python, registered in the engine's registry and run by it."""

import numpy as np
import pytest

import pickingdk


class TruthLocalizer:
    """Reports the simulated parts' true poses, shifted by `offset` mm along x."""

    def configure(self, params, context):
        self.offset = params["offset"] / 1000.0
        self.part = context["cell"]["part"]["name"]

    def localize(self, frame):
        poses = []
        for part in frame.ground_truth or []:
            pose = part["pose"].copy()
            pose[0, 3] += self.offset
            poses.append({"pose": pose, "score": part["visible_fraction"], "id": part["id"]})
        return poses


class Failing:
    def localize(self, frame):
        raise pickingdk.TimeoutError("no answer within 1 s")


SCHEMA = [{"key": "offset", "type": "double", "default": 0.0, "min": -100, "max": 100,
           "unit": "mm", "doc": "Shift of every pose along x."}]


@pytest.fixture(scope="module", autouse=True)
def registered():
    pickingdk.register_localization("PyTruthLocalizer", TruthLocalizer, "true poses", SCHEMA)
    pickingdk.register_localization("PyFailingLocalizer", Failing)


def test_a_python_localizer_is_listed_created_and_called(demo_archive):
    names = {i["name"] for i in pickingdk.implementations("localization")}
    assert {"PyTruthLocalizer", "PyFailingLocalizer"} <= names
    assert pickingdk.defaults("localization", "PyTruthLocalizer") == {"offset": 0.0}
    archive = pickingdk.open_archive(demo_archive)
    camera = pickingdk.create("capture3d", "VirtualCapture", {"part_count": 3,
                                                              "resolution_scale": 0.25},
                              archive=archive)
    frame = camera.capture3d()
    localizer = pickingdk.create("localization", "PyTruthLocalizer", {"offset": 2},
                                 archive=archive)
    poses = localizer.localize(frame)
    assert len(poses) == 3
    truth = {t["id"]: t["pose"] for t in frame.ground_truth}
    for p in poses:
        assert p["pose"][0, 3] - truth[p["id"]][0, 3] == pytest.approx(0.002)
    scores = [p["score"] for p in poses]
    assert scores == sorted(scores, reverse=True)


def test_its_parameters_and_errors_are_the_engines(demo_archive):
    with pytest.raises(pickingdk.InvalidParameterError) as caught:
        pickingdk.create("localization", "PyTruthLocalizer", {"offset": 500})
    assert [path for path, _ in caught.value.issues] == ["localization.offset"]
    failing = pickingdk.create("localization", "PyFailingLocalizer")
    with pytest.raises(pickingdk.TimeoutError, match="no answer within 1 s"):
        failing.localize(pickingdk.Frame.from_points(np.zeros((3, 3))))
    with pytest.raises(pickingdk.DuplicateNameError):
        pickingdk.register_localization("PyTruthLocalizer", TruthLocalizer)


def test_the_runner_runs_a_pipeline_with_the_python_localizer(ground_truth_archive):
    archive = pickingdk.open_archive(ground_truth_archive)
    pipeline = archive.pipeline
    pipeline["services"]["localization"] = {"plugin": "PyTruthLocalizer", "params": {}}
    for camera in ("capture3d", "capture2d"):  # one device serves both
        pipeline["services"][camera]["params"].update(part_count=2, resolution_scale=0.5)
    archive.pipeline = pipeline
    problems = dict(archive.validate())
    assert "services.localization.plugin" not in problems, problems  # the registry knows it
    found = []
    report = pickingdk.Runner(archive).run(
        cycles=1, on_event=lambda e: found.extend(e["poses"]) if e["type"] == "poses_found" else None)
    assert len(found) == 2
    assert report["picks"] == 1, report
