#!/usr/bin/python3
"""Writes the demo cell's robot and tool meshes as simple closed STL solids.

The robot is a 6-axis arm of the 20 kg / 1.81 m class, built from boxes and cylinders in each
link's frame as resources/cells/demo/models/robot/kr20_r1810.urdf defines them (metres). The tool
is a vacuum cup on a 350 mm rod in the flange frame (millimetres, +Z out of the flange).

Usage: scripts/make_demo_robot_meshes.py [cell folder]   (default resources/cells/demo)
Standard library only.
"""

import math
import os
import struct
import sys

SEGMENTS = 32


def _normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def box(x0, x1, y0, y1, z0, z1):
    """Triangles of an axis-aligned box, counter-clockwise seen from outside."""
    p = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    tris = []
    for a, b, c, d in quads:
        tris.append((p[a], p[b], p[c]))
        tris.append((p[a], p[c], p[d]))
    return tris


def frustum(axis, centre, r0, r1, s0, s1, segments=SEGMENTS):
    """A closed cylinder (r0 == r1) or cone frustum along `axis` ('x', 'y' or 'z') from s0 to s1,
    radius r0 at s0 and r1 at s1, its axis through `centre`: (y, z) for 'x', (z, x) for 'y',
    (x, y) for 'z'."""

    def point(s, r, angle):
        a, b = r * math.cos(angle), r * math.sin(angle)
        if axis == "z":
            return (centre[0] + a, centre[1] + b, s)
        if axis == "x":
            return (s, centre[0] + a, centre[1] + b)
        return (centre[1] + b, s, centre[0] + a)  # y: keeps the ring counter-clockwise about +y

    tris = []
    for i in range(segments):
        t0 = 2 * math.pi * i / segments
        t1 = 2 * math.pi * (i + 1) / segments
        a0, a1 = point(s0, r0, t0), point(s0, r0, t1)
        b0, b1 = point(s1, r1, t0), point(s1, r1, t1)
        tris.append((a0, a1, b1))
        tris.append((a0, b1, b0))
        tris.append((point(s0, 0, 0), a1, a0))
        tris.append((point(s1, 0, 0), b0, b1))
    return tris


def write_stl(path, triangles, name):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        header = ("PickingDK demo mesh: " + name).encode()[:80]
        f.write(header.ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for a, b, c in triangles:
            f.write(struct.pack("<3f", *_normal(a, b, c)))
            for v in (a, b, c):
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))


def robot_links():
    """Each link's solids in its own frame (see the URDF's joint origins)."""
    return {
        # Floor plate and pedestal; joint_1 sits on top at z = 0.22.
        "base_link": box(-0.20, 0.20, -0.20, 0.20, 0.0, 0.04)
        + frustum("z", (0, 0), 0.17, 0.15, 0.04, 0.215),
        # Turntable and the shoulder housing around A2 at (0.16, 0, 0.30).
        "link_1": frustum("z", (0, 0), 0.16, 0.16, 0.005, 0.10)
        + box(-0.16, 0.22, -0.15, 0.15, 0.08, 0.36)
        + frustum("y", (0.30, 0.16), 0.12, 0.12, -0.17, 0.17),
        # Upper arm, A2 at the origin, A3 at z = 0.78.
        "link_2": frustum("y", (0, 0), 0.13, 0.13, -0.19, 0.19)
        + box(-0.085, 0.085, -0.10, 0.10, 0.08, 0.70)
        + frustum("y", (0.78, 0), 0.11, 0.11, -0.17, 0.17),
        # Elbow housing with the A4 motor behind A3; the forearm axis is at z = 0.15.
        "link_3": box(-0.20, 0.18, -0.13, 0.13, -0.09, 0.24)
        + frustum("x", (0, 0.15), 0.09, 0.09, 0.18, 0.30),
        # Forearm tube to the wrist fork at A5, x = 0.56.
        "link_4": frustum("x", (0, 0), 0.085, 0.07, 0.0, 0.46)
        + box(0.44, 0.60, -0.09, 0.09, -0.07, 0.07),
        # Wrist hub around A5 and the A6 housing towards the flange.
        "link_5": frustum("y", (0, 0), 0.065, 0.065, -0.075, 0.075)
        + frustum("x", (0, 0), 0.055, 0.05, 0.0, 0.123),
        # Flange disk whose face is the flange frame (link_6 origin).
        "link_6": frustum("x", (0, 0), 0.05, 0.05, -0.03, 0.0),
    }


def vacuum_tool():
    """Adapter plate, rod and cup in the flange frame, millimetres; the cup lip is at z = 350.

    The long rod lets the wrist stay above the bin's rim while the cup reaches the floor."""
    return (
        frustum("z", (0, 0), 40, 40, 0, 15)
        + frustum("z", (0, 0), 12, 12, 15, 320)
        + frustum("z", (0, 0), 18, 18, 320, 336)
        + frustum("z", (0, 0), 18, 15, 336, 350)
    )


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    cell = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "resources", "cells", "demo")
    for name, tris in robot_links().items():
        write_stl(os.path.join(cell, "models", "robot", "meshes", name + ".stl"), tris, name)
    write_stl(os.path.join(cell, "models", "tool", "vacuum_tool.stl"), vacuum_tool(), "vacuum tool")
    print("wrote robot and tool meshes under", cell)


if __name__ == "__main__":
    main()
