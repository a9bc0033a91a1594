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


def test_a_python_localizer_clears_the_demo_bin(ground_truth_archive):
    # The whole demo pile, run until the bin is empty with the Python localizer in the loop.
    archive = pickingdk.open_archive(ground_truth_archive)
    pipeline = archive.pipeline
    pipeline["services"]["localization"] = {"plugin": "PyTruthLocalizer", "params": {}}
    archive.pipeline = pipeline
    localized = []
    report = pickingdk.Runner(archive).run(
        cycles=0,
        on_event=lambda e: localized.append(len(e["poses"])) if e["type"] == "poses_found" else None)
    assert report["bin_empty"], report
    assert report["parts_left"] == 0, report
    assert report["picks"] == 13, report
    assert report["wrong_picks"] == 0, report
    assert localized[0] == 13 and localized[-1] == 0, localized


def _rpy(roll, pitch, yaw):
    """Rotation of fixed-axis roll, pitch, yaw (as cell.json writes them)."""
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


class TopDownGrasping(pickingdk.Grasping):
    """Grasps at the cell's grasp points whose approach is within `max_tilt` of straight down,
    highest part first: grasp planning in numpy."""

    def configure(self, params, context):
        self.max_tilt = np.radians(params["max_tilt"])
        self.points = []
        for point in context["cell"]["part"]["grasp_points"]:
            transform = np.eye(4)
            transform[:3, :3] = _rpy(*point["pose"]["rpy"])
            transform[:3, 3] = point["pose"]["position"]
            self.points.append((transform, point["approach_distance"]))
        self.requests = 0

    def compute_grasps(self, request):
        self.requests += 1
        grasps = []
        for part in request["poses"]:
            if part["id"] in request["avoid"]:
                continue
            for index, (in_part, approach) in enumerate(self.points):
                tcp = part["pose"] @ in_part
                if tcp[2, 2] > -np.cos(self.max_tilt):  # the TCP's +Z must point down
                    continue
                grasps.append({"object_id": part["id"], "tcp_pose": tcp, "grasp_point": index,
                               "approach_distance": approach, "score": float(tcp[2, 3])})
        return grasps


class ReplayCamera(pickingdk.Capture3D):
    """Hands out frames recorded before (any pickingdk.Frame), one per capture."""

    frames = []

    def connect(self):
        self.next = 0

    def capture3d(self):
        if self.next >= len(self.frames):
            raise pickingdk.TimeoutError("no recorded frame left")
        frame = self.frames[self.next]
        self.next += 1
        return frame


def test_python_grasping_and_capture_services_are_registered_with_their_schemas():
    pickingdk.register_grasping("PyTopDownGrasping", TopDownGrasping, "top-down grasps",
                                [{"key": "max_tilt", "type": "double", "default": 30.0,
                                  "min": 0, "max": 90, "unit": "deg"}])
    pickingdk.register_capture3d("PyReplayCamera", ReplayCamera, "recorded frames")
    assert "PyTopDownGrasping" in {i["name"] for i in pickingdk.implementations("grasping")}
    assert "PyReplayCamera" in {i["name"] for i in pickingdk.implementations("capture3d")}
    assert pickingdk.defaults("grasping", "PyTopDownGrasping") == {"max_tilt": 30.0}
    with pytest.raises(pickingdk.InvalidInputError, match="compute_grasps"):
        pickingdk.register_grasping("PyNotCallable", 42)
    camera = pickingdk.create("capture3d", "PyReplayCamera")
    with pytest.raises(pickingdk.TimeoutError, match="no recorded frame left"):
        camera.capture3d()  # the service's own error code reaches the caller


def test_a_python_grasping_service_runs_in_a_pipeline(ground_truth_archive):
    archive = pickingdk.open_archive(ground_truth_archive)
    pipeline = archive.pipeline
    pipeline["services"]["grasping"] = {"plugin": "PyTopDownGrasping", "params": {"max_tilt": 40}}
    for camera in ("capture3d", "capture2d"):
        pipeline["services"][camera]["params"].update(part_count=3)
    archive.pipeline = pipeline
    problems = dict(archive.validate())  # the manifest, written before, does not list it
    assert set(problems) <= {"manifest.json: required_plugins"}, problems
    chosen = []
    report = pickingdk.Runner(archive).run(
        cycles=1, on_event=lambda e: chosen.append(e["grasp"]) if e["type"] == "grasp_chosen"
        else None)
    assert report["picks"] == 1, report
    assert len(chosen) == 1 and chosen[0]["tcp_pose"][2, 2] < -np.cos(np.radians(40))


def test_a_python_camera_feeds_ppf_localization_in_a_pipeline(demo_archive):
    archive = pickingdk.open_archive(demo_archive)
    recorder = pickingdk.create("capture3d", "VirtualCapture", {"part_count": 4}, archive=archive)
    ReplayCamera.frames = [recorder.capture3d()]
    pipeline = archive.pipeline
    assert pipeline["services"]["localization"]["plugin"] == "PPFLocalization"
    pipeline["services"]["capture3d"] = {"plugin": "PyReplayCamera", "params": {}}
    pipeline["services"].pop("capture2d", None)
    archive.pipeline = pipeline
    problems = dict(archive.validate())
    assert set(problems) <= {"manifest.json: required_plugins"}, problems
    events = []
    report = pickingdk.Runner(archive).run(cycles=1, on_event=events.append)
    frames = [e["frame"] for e in events if e["type"] == "frame_captured"]
    assert [f.source for f in frames] == ["PyReplayCamera"]
    assert frames[0].points.shape == ReplayCamera.frames[0].points.shape
    found = [e["poses"] for e in events if e["type"] == "poses_found"]
    assert found and len(found[0]) >= 1, report  # PPF localized parts in the Python camera's frame
    assert report["cycles"][0]["poses_found"] == len(found[0])
