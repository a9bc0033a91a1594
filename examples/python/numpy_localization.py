"""A Localization service written in numpy, running in the demo cell's pipeline.

`SegmentIcpLocalization` takes the part masks of the frame (the simulated sensor's instance mask
here; in a real cell the masks of a 2D segmentation network) and fits the part's CAD model to the
points of each mask: the model is read from its binary STL and sampled, a first guess aligns the
principal axes of model and points (four turns), and point-to-point ICP with nearest neighbours
found by brute force refines it. The pipeline's own localizer is replaced by it, the rest of the
cell (camera, grasping, planner, robot, gripper) stays the C++ plugins of the archive.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/numpy_localization.py \\
        build/resources/cells/demo_ground_truth.pdk 3
"""

import pathlib
import sys

import numpy as np

import pickingdk

# Four turns by 180 degrees (and none) about the principal axes: the guesses ICP starts from.
FLIPS = [np.diag(d) for d in ((1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1))]


def read_stl(path, scale):
    """Triangles (n, 3, 3) of a binary STL file, in metres."""
    raw = pathlib.Path(path).read_bytes()
    count = int(np.frombuffer(raw, "<u4", 1, 80)[0])
    record = np.dtype([("normal", "<f4", 3), ("vertices", "<f4", (3, 3)), ("attribute", "<u2")])
    return np.frombuffer(raw, record, count, 84)["vertices"].astype(np.float64) * scale


def sample_surface(triangles, count, rng):
    """`count` points spread evenly over the triangles' area."""
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    chosen = rng.choice(len(triangles), count, p=area / area.sum())
    u, v = rng.random((2, count))
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    return a[chosen] + u[:, None] * (b - a)[chosen] + v[:, None] * (c - a)[chosen]


def principal_axes(points):
    """Centroid and right-handed principal axes (columns, largest spread first)."""
    centre = points.mean(axis=0)
    _, vectors = np.linalg.eigh(np.cov((points - centre).T))
    axes = vectors[:, ::-1]
    if np.linalg.det(axes) < 0:
        axes[:, 2] *= -1
    return centre, axes


def kabsch(source, target):
    """The rigid transform (R, t) that moves `source` onto `target` in the least-squares sense."""
    cs, ct = source.mean(axis=0), target.mean(axis=0)
    u, _, vt = np.linalg.svd((source - cs).T @ (target - ct))
    d = np.sign(np.linalg.det(vt.T @ u.T))
    rotation = vt.T @ np.diag([1, 1, d]) @ u.T
    return rotation, ct - rotation @ cs


def icp(scene, model, rotation, translation, iterations):
    """Refines model -> world (R, t) so that the scene points lie on the model; the mean distance
    of the scene points to the model after it."""
    for _ in range(iterations):
        in_model = (scene - translation) @ rotation  # world -> model frame
        nearest = np.argmin(((in_model[:, None, :] - model[None, :, :]) ** 2).sum(-1), axis=1)
        rotation, translation = kabsch(model[nearest], scene)
    in_model = (scene - translation) @ rotation
    residual = np.sqrt(((in_model[:, None, :] - model[None, :, :]) ** 2).sum(-1).min(axis=1))
    return rotation, translation, residual


class SegmentIcpLocalization(pickingdk.Localization):
    def configure(self, params, context):
        part = context["cell"]["part"]
        triangles = read_stl(pathlib.Path(context["data_dir"]) / part["mesh"], part["mesh_scale"])
        self.rng = np.random.default_rng(context["seed"])
        self.model = sample_surface(triangles, params["model_points"], self.rng)
        self.model_centre, self.model_axes = principal_axes(self.model)
        self.scene_points = params["scene_points"]
        self.iterations = params["iterations"]
        self.inlier = params["inlier_distance"] / 1000.0
        self.min_points = params["min_points"]

    def localize(self, frame):
        if frame.instance_mask is None:
            raise pickingdk.InvalidInputError("SegmentIcpLocalization needs part masks; this "
                                              "frame has no instance mask")
        camera = frame.world_from_camera
        points = frame.points.reshape(-1, 3)
        masks = frame.instance_mask.reshape(-1)
        measured = np.isfinite(points).all(axis=1)
        poses = []
        for label in np.unique(masks[measured & (masks > 0)]):
            inside = points[measured & (masks == label)]
            if len(inside) < self.min_points:
                continue
            if len(inside) > self.scene_points:
                inside = inside[self.rng.choice(len(inside), self.scene_points, replace=False)]
            scene = inside.astype(np.float64) @ camera[:3, :3].T + camera[:3, 3]
            centre, axes = principal_axes(scene)
            best = None
            for flip in FLIPS:  # model axes onto the points' axes, each of four ways
                rotation = axes @ flip @ self.model_axes.T
                translation = centre - rotation @ self.model_centre
                fit = icp(scene, self.model, rotation, translation, self.iterations)
                if best is None or fit[2].mean() < best[2].mean():
                    best = fit
            rotation, translation, residual = best
            pose = np.eye(4)
            pose[:3, :3], pose[:3, 3] = rotation, translation
            poses.append({"id": int(label) - 1, "pose": pose,
                          "score": float((residual < self.inlier).mean())})
        return poses


SCHEMA = [
    {"key": "model_points", "type": "int", "default": 1500, "min": 100, "max": 20000,
     "doc": "Points sampled on the CAD model."},
    {"key": "scene_points", "type": "int", "default": 300, "min": 50, "max": 5000,
     "doc": "Points of each mask that ICP fits."},
    {"key": "iterations", "type": "int", "default": 15, "min": 1, "max": 100},
    {"key": "inlier_distance", "type": "double", "default": 2.0, "min": 0.1, "max": 20,
     "unit": "mm", "doc": "A point this close to the model counts towards the score."},
    {"key": "min_points", "type": "int", "default": 200, "min": 10, "max": 100000,
     "doc": "Masks with fewer measured points are left out (parts mostly hidden)."},
]


def main(archive_path, cycles):
    pickingdk.register_localization("SegmentIcpLocalization", SegmentIcpLocalization,
                                    "part masks + CAD model ICP, in numpy", SCHEMA)
    archive = pickingdk.open_archive(archive_path)
    pipeline = archive.pipeline
    pipeline["services"]["localization"] = {"plugin": "SegmentIcpLocalization", "params": {}}
    archive.pipeline = pipeline
    # The archive's manifest lists the plugins it was packed with, not this Python localizer.
    problems = [(path, message) for path, message in archive.validate()
                if path != "manifest.json: required_plugins"]
    if problems:
        sys.exit("\n".join(f"{path}: {message}" for path, message in problems))

    def on_event(event):
        if event["type"] == "poses_found":
            scores = ", ".join(f"{p['score']:.2f}" for p in event["poses"])
            print(f"cycle {event['cycle']}: {len(event['poses'])} parts fitted (scores {scores})")
        elif event["type"] == "cycle_finished":
            print(f"cycle {event['cycle']}: {event['message']}")

    report = pickingdk.Runner(archive).run(cycles=cycles, on_event=on_event)
    print(f"{len(report['cycles'])} cycles, {report['picks']} picked, "
          f"{report['wrong_picks']} wrong picks, {report['end_reason']}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/resources/cells/demo_ground_truth.pdk",
         int(sys.argv[2]) if len(sys.argv) > 2 else 3)
