#!/usr/bin/python3
"""Writes the part of the ur10_bushing example cell: a flanged bushing, binary STL in metres.

A body of revolution about z: a flange 124 mm across and 10 mm thick, a conical hub tapering from
44 mm across at the flange to 18 mm across 22 mm above it, a 10 mm bore through both. The model
origin is the centre of the flange's bottom face, +z points up the hub. Both flange faces are rings
at least 40 mm wide beside the hub, room for a 30 mm vacuum cup whichever side lies up; lying
flange down the flange top is 10 mm above the floor, clear of the grasp search's floor padding.
The hub's narrow end does not hold the part upside down: a bushing that lands on it tips onto the
flange's rim, its flange face tilted about 22 deg.

    usage: scripts/make_flanged_bushing_part.py [output.stl]
           (default: resources/cells/ur10_bushing/models/part/flanged_bushing.stl)

Standard library only; the STL writer comes from scripts/make_demo_robot_meshes.py. The script
checks that the mesh is closed (every edge shared by exactly two triangles in opposite directions)
and that its normals point outwards (positive signed volume within 1 % of Pappus' volume of the
profile) before it writes anything.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_demo_robot_meshes import write_stl  # noqa: E402

FLANGE_RADIUS = 0.062
FLANGE_THICKNESS = 0.010
HUB_BASE_RADIUS = 0.022  # where the hub meets the flange
HUB_END_RADIUS = 0.009
HUB_HEIGHT = 0.022       # above the flange
BORE_RADIUS = 0.005
SEGMENTS = 96


def profile():
    """Half cross-section in the (r, z) plane, counter-clockwise; r > 0 everywhere."""
    top = FLANGE_THICKNESS + HUB_HEIGHT
    return [(BORE_RADIUS, 0.0), (FLANGE_RADIUS, 0.0), (FLANGE_RADIUS, FLANGE_THICKNESS),
            (HUB_BASE_RADIUS, FLANGE_THICKNESS), (HUB_END_RADIUS, top), (BORE_RADIUS, top)]


def build_mesh():
    """Revolves the profile about z; returns (vertices, triangles) with outward winding."""
    poly = profile()
    n = len(poly)
    vertices = []
    for k in range(SEGMENTS):
        a = 2 * math.pi * k / SEGMENTS
        vertices += [(r * math.cos(a), r * math.sin(a), z) for r, z in poly]
    triangles = []
    for k in range(SEGMENTS):
        k1 = (k + 1) % SEGMENTS
        for i in range(n):
            j = (i + 1) % n
            a, b = k * n + i, k * n + j        # profile edge i -> j at angle step k
            c, d = k1 * n + j, k1 * n + i      # the same edge one step on about +z
            triangles += [(a, d, c), (a, c, b)]
    return vertices, triangles


def check_closed_outward(vertices, triangles):
    edges = {}
    for t in triangles:
        for k in range(3):
            e = (t[k], t[(k + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    for (a, b), count in edges.items():
        if count != 1 or edges.get((b, a)) != 1:
            raise RuntimeError(f"edge {a}-{b} is not shared by exactly two opposite triangles")

    def det(p, q, r):
        return (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
                + p[2] * (q[0] * r[1] - q[1] * r[0]))

    volume = sum(det(vertices[a], vertices[b], vertices[c]) for a, b, c in triangles) / 6
    poly = profile()
    pairs = list(zip(poly, poly[1:] + poly[:1]))
    area = 0.5 * sum(p[0] * q[1] - q[0] * p[1] for p, q in pairs)
    centroid_r = sum((p[0] + q[0]) * (p[0] * q[1] - q[0] * p[1]) for p, q in pairs) / (6 * area)
    expected = 2 * math.pi * centroid_r * area
    if not (volume > 0 and abs(volume - expected) < 0.01 * expected):
        raise RuntimeError(f"signed volume {volume} differs from {expected}: normals point inwards?")
    return volume


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        root, "resources", "cells", "ur10_bushing", "models", "part", "flanged_bushing.stl")
    vertices, triangles = build_mesh()
    volume = check_closed_outward(vertices, triangles)
    write_stl(os.path.abspath(out), [tuple(vertices[i] for i in t) for t in triangles],
              "flanged bushing 124 x 32 mm, m")
    print(f"{out}: {len(triangles)} triangles, closed, volume {volume * 1e9:.0f} mm^3")


if __name__ == "__main__":
    main()
