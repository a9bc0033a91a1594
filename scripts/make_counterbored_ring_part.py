#!/usr/bin/python3
"""Writes the part of the ur10_ring example cell: a counterbored spacer ring, binary STL in metres.

A body of revolution about z: a ring 124 mm across and 12 mm thick with a 20 mm bore; on its top
face a counterbore 40 mm across and 4 mm deep and a 5 mm x 45 deg chamfer on the outer edge. The
model origin is the centre of the bottom face, +z points out of the top face. The ring lies flat on
either face; both offer a flat ring at least 37 mm wide, room for a 30 mm vacuum cup, 12 mm above
the floor. The counterbore and the chamfer tell the faces apart from above: a pose turned over
would put a recess or a bevel where the sensor sees flat face, or face where it sees none.

    usage: scripts/make_counterbored_ring_part.py [output.stl]
           (default: resources/cells/ur10_ring/models/part/counterbored_ring.stl)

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
from make_hat_part import check_edges_paired, cross, dot  # noqa: E402

OUTER_RADIUS = 0.062
THICKNESS = 0.012
BORE_RADIUS = 0.010
COUNTERBORE_RADIUS = 0.020
COUNTERBORE_DEPTH = 0.004
CHAMFER = 0.005          # 45 deg, on the top face's outer edge
SEGMENTS = 96


def profile():
    """Half cross-section in the (r, z) plane, counter-clockwise; r > 0 everywhere."""
    r, t, c = OUTER_RADIUS, THICKNESS, CHAMFER
    return [(BORE_RADIUS, 0.0), (r, 0.0), (r, t - c), (r - c, t), (COUNTERBORE_RADIUS, t),
            (COUNTERBORE_RADIUS, t - COUNTERBORE_DEPTH), (BORE_RADIUS, t - COUNTERBORE_DEPTH)]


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
    check_edges_paired(triangles)
    volume = sum(dot(vertices[a], cross(vertices[b], vertices[c])) for a, b, c in triangles) / 6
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
        root, "resources", "cells", "ur10_ring", "models", "part", "counterbored_ring.stl")
    vertices, triangles = build_mesh()
    volume = check_closed_outward(vertices, triangles)
    write_stl(os.path.abspath(out), [tuple(vertices[i] for i in t) for t in triangles],
              "counterbored ring 124 x 12 mm, m")
    print(f"{out}: {len(triangles)} triangles, closed, volume {volume * 1e9:.0f} mm^3")


if __name__ == "__main__":
    main()
