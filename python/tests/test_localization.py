"""PPFLocalization called from Python on a synthetic frame of the demo cell."""

import numpy as np

import pickingdk


def _rotation_error_deg(estimate, truth, symmetry_order):
    """Smallest angle between two rotations over the part's n-fold symmetry about model z."""
    best = 180.0
    for k in range(symmetry_order):
        a = 2 * np.pi * k / symmetry_order
        turn = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
        relative = estimate[:3, :3].T @ truth[:3, :3] @ turn
        cos = np.clip((np.trace(relative) - 1) / 2, -1, 1)
        best = min(best, np.degrees(np.arccos(cos)))
    return best


def test_ppf_finds_a_part_of_a_synthetic_frame(demo_archive):
    archive = pickingdk.open_archive(demo_archive)
    pipeline = archive.pipeline
    camera = pickingdk.create("capture3d", "VirtualCapture",
                              dict(pipeline["services"]["capture3d"]["params"], part_count=4),
                              archive=archive, seed=3)
    frame = camera.capture3d()
    localizer = pickingdk.create("localization", "PPFLocalization",
                                 pipeline["services"]["localization"]["params"], archive=archive)
    poses = localizer.localize(frame)
    assert poses, localizer.log()
    assert all(p["pose"].shape == (4, 4) for p in poses)
    scores = [p["score"] for p in poses]
    assert scores == sorted(scores, reverse=True)

    order = archive.cell["part"]["symmetry"]["discrete_order"]
    best = poses[0]["pose"]
    errors = [(np.linalg.norm(best[:3, 3] - t["pose"][:3, 3]) * 1000,
               _rotation_error_deg(best, t["pose"], order)) for t in frame.ground_truth]
    position_mm, rotation_deg = min(errors)
    assert position_mm < 5.0, errors
    assert rotation_deg < 3.0, errors


def test_other_python_threads_run_while_ppf_localizes(demo_archive):
    import threading
    archive = pickingdk.open_archive(demo_archive)
    camera = pickingdk.create("capture3d", "VirtualCapture", {"part_count": 6}, archive=archive,
                              seed=5)
    frame = camera.capture3d()
    localizer = pickingdk.create("localization", "PPFLocalization", archive=archive)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            done.wait(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    before = len(ticks)
    localizer.localize(frame)  # holds no GIL while it computes
    during = len(ticks) - before
    done.set()
    counter.join()
    assert during > 10
