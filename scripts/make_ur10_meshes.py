#!/usr/bin/python3
"""Writes the meshes of the UR10-class arm of the ur10_ring example cell as closed STL solids.

Each link is built from cylinders in its own frame as
resources/cells/ur10_ring/models/ur10_description/urdf/ur10.urdf defines it (metres), in the
layout of a ROS description package: meshes/visual/<link>.stl (48 segments per circle) and
meshes/collision/<link>.stl (the same solids with 16 segments), equal file names in both folders.
The solids are modelled on Universal Robots' published UR10 dimensions; they are not the vendor's
meshes. It also writes the cell's tool, the demo's vacuum cup on a 350 mm rod
(models/tool/vacuum_tool.stl, millimetres). The cylinder, tool and STL helpers come from
scripts/make_demo_robot_meshes.py.

Usage: scripts/make_ur10_meshes.py [cell folder]   (default resources/cells/ur10_ring)
Standard library only.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_demo_robot_meshes import frustum, vacuum_tool, write_stl  # noqa: E402

# Offsets between the joint frames (the URDF's joint origins), metres.
SHOULDER_HEIGHT = 0.1273   # d1
SHOULDER_OFFSET = 0.220941
UPPER_ARM = 0.612          # |a2|
ELBOW_OFFSET = -0.1719
FOREARM = 0.5723           # |a3|
WRIST_1_OFFSET = 0.1149    # shoulder + elbow + wrist 1 offsets = d4 = 0.163941
WRIST_2_LENGTH = 0.1157    # d5
WRIST_3_LENGTH = 0.0922    # d6


def cylinder(axis, centre, radius, s0, s1, segments):
    return frustum(axis, centre, radius, radius, s0, s1, segments)


def links(segments):
    """Each link's solids in its own frame; `segments` per circle."""
    c = lambda axis, centre, r, s0, s1: cylinder(axis, centre, r, s0, s1, segments)  # noqa: E731
    return {
        # Mounting flange on the floor and the base housing up to the shoulder pan joint.
        "base_link": c("z", (0, 0), 0.095, 0.0, 0.038) + c("z", (0, 0), 0.075, 0.038, 0.09),
        # Shoulder pan housing (about z) and the shoulder lift housing (about y) beside it.
        "shoulder_link": c("z", (0, 0), 0.075, -0.04, 0.075)
        + c("y", (0, 0), 0.075, 0.0, SHOULDER_OFFSET - 0.05),
        # Shoulder hub, upper arm tube along z, elbow housing offset towards the forearm.
        "upper_arm_link": c("y", (0, 0), 0.075, -0.05, 0.075)
        + c("z", (0, 0), 0.058, 0.07, UPPER_ARM - 0.05)
        + c("y", (UPPER_ARM, 0), 0.062, ELBOW_OFFSET + 0.06, 0.06),
        # Elbow hub, forearm tube along z, wrist 1 housing at its end.
        "forearm_link": c("y", (0, 0), 0.06, -0.06, 0.06)
        + c("z", (0, 0), 0.045, 0.055, FOREARM - 0.045)
        + c("y", (FOREARM, 0), 0.047, -0.05, 0.05),
        # Wrist 1 hub (about y) out to the wrist 2 housing (about z).
        "wrist_1_link": c("y", (0, 0), 0.045, 0.05, WRIST_1_OFFSET - 0.045)
        + c("z", (0, WRIST_1_OFFSET), 0.047, -0.055, 0.055),
        # Wrist 2 hub (about z) out to the wrist 3 housing (about y).
        "wrist_2_link": c("z", (0, 0), 0.045, 0.055, WRIST_2_LENGTH - 0.045)
        + c("y", (WRIST_2_LENGTH, 0), 0.047, -0.055, 0.055),
        # Wrist 3 hub and the tool flange whose face is tool0 (y = d6).
        "wrist_3_link": c("y", (0, 0), 0.045, 0.055, WRIST_3_LENGTH - 0.01)
        + c("y", (0, 0), 0.0315, WRIST_3_LENGTH - 0.01, WRIST_3_LENGTH),
    }


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    cell = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        root, "resources", "cells", "ur10_ring")
    package = os.path.join(cell, "models", "ur10_description")
    for kind, segments in (("visual", 48), ("collision", 16)):
        for name, tris in links(segments).items():
            write_stl(os.path.join(package, "meshes", kind, name + ".stl"), tris,
                      f"UR10-class {name} ({kind})")
    write_stl(os.path.join(cell, "models", "tool", "vacuum_tool.stl"), vacuum_tool(), "vacuum tool")
    print("wrote the robot's visual and collision meshes and the tool under", cell)


if __name__ == "__main__":
    main()
