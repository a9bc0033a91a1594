"""Capture a synthetic frame of the demo cell, localize its parts with PPF, and compare each pose
with the simulation's ground truth.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/localize_virtual_frame.py \
        build/resources/cells/demo.pdk
"""

import sys

import numpy as np

import pickingdk


def main(archive_path):
    archive = pickingdk.open_archive(archive_path)
    services = archive.pipeline["services"]
    camera = pickingdk.create("capture3d", "VirtualCapture", services["capture3d"]["params"],
                              archive=archive, seed=3)
    frame = camera.capture3d()
    points = frame.points  # (height, width, 3) float32, a view of the engine's buffer
    print(f"{frame}: {np.isfinite(points[..., 2]).sum()} measured points")

    localizer = pickingdk.create("localization", services["localization"]["plugin"],
                                 services["localization"]["params"], archive=archive)
    poses = localizer.localize(frame)
    truth = frame.ground_truth
    for pose in poses:
        nearest = min(np.linalg.norm(pose["pose"][:3, 3] - t["pose"][:3, 3]) for t in truth)
        print(f"part at {np.round(pose['pose'][:3, 3], 3)} m, score {pose['score']:.2f}, "
              f"{nearest * 1000:.1f} mm from the nearest true part")
    print(f"{len(poses)} of {len(truth)} parts found")


if __name__ == "__main__":
    try:
        main(sys.argv[1] if len(sys.argv) > 1 else "build/resources/cells/demo.pdk")
    except pickingdk.Error as error:
        sys.exit(f"{type(error).__name__}: {error.message}")
