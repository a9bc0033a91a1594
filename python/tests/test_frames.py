"""Frames of the virtual camera as numpy arrays: shapes, dtypes, no copies, ground truth."""

import gc

import numpy as np

import pickingdk


def _capture(archive_path, **params):
    archive = pickingdk.open_archive(archive_path)
    camera = pickingdk.create("capture3d", "VirtualCapture", params, archive=archive, seed=7)
    return camera.capture3d()


def test_a_virtual_frame_is_a_numpy_view_without_copy(demo_archive):
    frame = _capture(demo_archive, part_count=4, resolution_scale=0.25)
    points = frame.points
    assert points.dtype == np.float32
    assert points.shape == (frame.height, frame.width, 3)
    assert frame.height > 1 and frame.width > 1
    intrinsics = frame.intrinsics
    assert (intrinsics["height"], intrinsics["width"]) == points.shape[:2]
    # No copy: the array is a view of the frame's own buffer, and two views share it.
    assert points.base is frame
    assert np.shares_memory(points, frame.points)
    assert not points.flags.writeable
    valid = np.isfinite(points[..., 2])
    assert valid.sum() > 0.5 * valid.size
    assert np.all(points[valid][:, 2] > 0)  # in front of the camera

    depth = frame.depth
    assert depth.dtype == np.float32 and depth.shape == points.shape[:2]
    assert depth.base is frame
    gray = frame.gray
    assert gray.dtype == np.uint8 and gray.shape == points.shape[:2]
    mask = frame.instance_mask
    assert mask.dtype == np.uint16 and mask.shape == points.shape[:2]


def test_the_array_keeps_its_frame_alive(demo_archive):
    points = _capture(demo_archive, part_count=2, resolution_scale=0.2).points
    gc.collect()
    total = np.nansum(points)  # reading after the frame object is gone from Python
    assert np.isfinite(total) and total != 0


def test_poses_are_4x4_float64_and_ground_truth_comes_with_the_frame(demo_archive):
    frame = _capture(demo_archive, part_count=5, resolution_scale=0.25)
    world_from_camera = frame.world_from_camera
    assert world_from_camera.shape == (4, 4) and world_from_camera.dtype == np.float64
    assert np.allclose(world_from_camera[:3, :3] @ world_from_camera[:3, :3].T, np.eye(3))
    truth = frame.ground_truth
    assert len(truth) == 5
    for part in truth:
        assert part["pose"].shape == (4, 4) and part["pose"].dtype == np.float64
        assert 0.0 <= part["visible_fraction"] <= 1.0
    ids = {part["id"] for part in truth}
    mask = frame.instance_mask
    seen = {int(v) - 1 for v in np.unique(mask[mask > 0])}  # mask holds id + 1
    assert seen and seen <= ids


def test_a_frame_from_python_points(demo_archive):
    points = np.random.default_rng(1).random((100, 3))
    frame = pickingdk.Frame.from_points(points)
    assert frame.points.shape == (100, 3)
    assert np.allclose(frame.points, points.astype(np.float32))
    assert frame.normals is None
