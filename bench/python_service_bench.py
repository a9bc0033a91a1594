"""What Python costs: a Python service per cycle against the same logic in C++, and handing a
1.3-megapixel cloud to numpy. A timed script, run by hand (bench/README.md, "Python"):

    PYTHONPATH=build/python PDK_DEMO_GROUND_TRUTH_ARCHIVE=build/resources/cells/demo_ground_truth.pdk \\
        /usr/bin/python3 bench/python_service_bench.py [REPEATS]

1. Handing a cloud to numpy: a 1280 x 1024 organized frame (1 310 720 points, 15.7 MB of
   float32 xyz); `frame.points` is timed (a read-only view of the engine's buffer, checked to
   share its memory with the frame: no copy).
2. A Localization per cycle: VirtualLocalization (C++) with its noise, misses and false
   detections at zero -- the true poses of the parts at least half visible -- against a Python
   class registered with register_localization doing the same on frame.ground_truth, both
   called through the engine (Service.localize) on the same demo frame (1280 x 1024, 13 parts).
   A Python localizer that returns [] at once shows the fixed cost of the call: taking the GIL,
   copying the frame for Python (it may keep it), converting the answer.
"""

import os
import statistics
import sys
import time

import numpy as np

import pickingdk


def timed(call, repeats):
    """Median and minimum wall seconds of `repeats` calls."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times)


class TruthLocalizer:
    """VirtualLocalization's answer without noise: the true poses of parts visible enough."""

    def configure(self, params, context):
        self.min_visible = params["min_visible_fraction"]

    def localize(self, frame):
        return [{"id": t["id"], "pose": t["pose"], "score": t["visible_fraction"]}
                for t in frame.ground_truth or [] if t["visible_fraction"] >= self.min_visible]


class NothingLocalizer:
    def localize(self, frame):
        return []


def main(repeats):
    print(f"pickingdk {pickingdk.__version__}, {os.cpu_count()} cores, load average "
          f"{os.getloadavg()[0]:.1f}")

    cloud = np.random.default_rng(1).random((1024, 1280, 3), dtype=np.float32)
    frame = pickingdk.Frame.from_points(cloud)
    view = frame.points
    assert view.shape == (1024, 1280, 3) and not view.flags.owndata and not view.flags.writeable
    assert np.shares_memory(view, frame.points), "frame.points copied the cloud"
    median, best = timed(lambda: frame.points, repeats * 100)
    copy_median, _ = timed(lambda: np.array(frame.points), repeats)
    print(f"hand a {view.shape[1]}x{view.shape[0]} cloud ({view.nbytes / 1e6:.1f} MB) to numpy: "
          f"median {median * 1e6:.1f} us, best {best * 1e6:.1f} us, no copy "
          f"(a copy would take {copy_median * 1e3:.2f} ms)")

    archive = pickingdk.open_archive(os.environ["PDK_DEMO_GROUND_TRUTH_ARCHIVE"])
    camera_params = archive.pipeline["services"]["capture3d"]["params"]
    camera = pickingdk.create("capture3d", "VirtualCapture", camera_params, archive=archive)
    demo = camera.capture3d()
    print(f"demo frame: {demo.width}x{demo.height}, {len(demo.ground_truth)} parts")

    exact = {"min_visible_fraction": 0.5, "position_noise": 0, "rotation_noise": 0,
             "miss_rate": 0, "false_detections": 0}
    cpp = pickingdk.create("localization", "VirtualLocalization", exact)
    pickingdk.register_localization("BenchTruth", TruthLocalizer, schema=[
        {"key": "min_visible_fraction", "type": "double", "default": 0.5, "min": 0, "max": 1}])
    pickingdk.register_localization("BenchNothing", NothingLocalizer)
    python = pickingdk.create("localization", "BenchTruth")
    nothing = pickingdk.create("localization", "BenchNothing")
    assert sorted(p["id"] for p in cpp.localize(demo)) == sorted(
        p["id"] for p in python.localize(demo)), "the two localizers disagree"
    for name, service in (("C++ VirtualLocalization", cpp), ("Python, same logic", python),
                          ("Python, returns []", nothing)):
        median, best = timed(lambda: service.localize(demo), repeats)
        print(f"{name:26s} per cycle: median {median * 1e3:.2f} ms, best {best * 1e3:.2f} ms")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 30)
