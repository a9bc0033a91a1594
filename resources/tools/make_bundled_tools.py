#!/usr/bin/python3
"""Writes the meshes of the bundled end-effectors the wizard offers (resources/tools/).

Each tool is a closed STL solid in its flange frame, millimetres, +Z out of the flange, built
from the same boxes and cylinders as the demo cell's vacuum rod (scripts/make_demo_robot_meshes.py);
its <name>.json next to it is the cell.json "tool" section (TCP, kind, cup/magnet radius, jaw
stroke). The demo cell's vacuum rod itself stays in resources/cells/demo/models/tool/ and is
offered through vacuum_rod.json.

Usage: resources/tools/make_bundled_tools.py   Standard library only.
"""

import importlib.util
import os

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location(
    "demo_meshes", os.path.join(HERE, "..", "..", "scripts", "make_demo_robot_meshes.py"))
demo = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(demo)
box, frustum, write_stl = demo.box, demo.frustum, demo.write_stl


def magnet_gripper():
    """An electro-permanent magnet (pole face 64 mm) on a 240 mm extension, face at z = 300.

    For ferromagnetic sheet-metal parts: the face lies flat on the part, so the TCP is the centre
    of the pole face."""
    return (
        frustum("z", (0, 0), 40, 40, 0, 15)      # ISO 9409 adapter plate
        + frustum("z", (0, 0), 15, 15, 15, 255)  # extension tube
        + frustum("z", (0, 0), 38, 38, 255, 290)  # magnet housing with the coil
        + frustum("z", (0, 0), 38, 32, 290, 300)  # pole shoe, 32 mm face radius
    )


def parallel_jaw_gripper(opening=80.0, finger=10.0):
    """A two-finger parallel gripper (80 mm stroke, 10 mm fingers) on a 135 mm extension.

    Jaws open along x; the inner faces of the open fingers are `opening` apart; the fingers reach
    to z = 310 and the TCP sits between the finger pads 10 mm above their tips (z = 300)."""
    half = opening / 2
    return (
        frustum("z", (0, 0), 40, 40, 0, 15)
        + frustum("z", (0, 0), 20, 20, 15, 150)
        + box(-60, 60, -30, 30, 150, 230)                        # gripper body with the slides
        + box(-half - finger, -half, -12, 12, 230, 310)          # finger, -x side
        + box(half, half + finger, -12, 12, 230, 310)            # finger, +x side
    )


def main():
    write_stl(os.path.join(HERE, "magnet_gripper.stl"), magnet_gripper(), "magnet gripper")
    write_stl(os.path.join(HERE, "parallel_jaw_gripper.stl"), parallel_jaw_gripper(),
              "parallel jaw gripper")
    print("wrote the bundled tool meshes under", HERE)


if __name__ == "__main__":
    main()
