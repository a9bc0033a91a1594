#!/usr/bin/python3
"""Writes the demo cell's hat-shaped sheet-metal part as a closed binary STL (millimetres).

The part is a hat channel extruded along x: two flanges, two vertical walls and a raised crown,
made of sheet of constant thickness. The model origin is the centre of the flange bottom plane,
+z points up towards the crown top.

    usage: scripts/make_hat_part.py [output.stl]
           (default: resources/cells/demo/models/part/hat_part.stl)

Standard library only. The script checks that the mesh it writes is closed (every edge shared by
exactly two triangles in opposite directions) and that its normals point outwards (positive signed
volume equal to profile area x length) before it writes anything.
"""

import os
import struct
import sys

LENGTH = 120.0        # along x, mm
WIDTH = 80.0          # overall, along y, mm
CROWN_WIDTH = 40.0    # outer width of the crown, mm
CROWN_HEIGHT = 25.0   # from the flange bottom to the crown top, mm
THICKNESS = 2.0       # sheet thickness, mm


def profile():
    """Hat cross-section in the y-z plane, counter-clockwise seen from +x."""
    w, c, h, t = WIDTH / 2, CROWN_WIDTH / 2, CROWN_HEIGHT, THICKNESS
    return [(-w, 0), (-(c - t), 0), (-(c - t), h - t), (c - t, h - t), (c - t, 0), (w, 0),
            (w, t), (c, t), (c, h), (-c, h), (-c, t), (-w, t)]


def signed_area(poly):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(poly, poly[1:] + poly[:1]))


def cross2(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def inside_or_on(p, a, b, c):
    return cross2(a, b, p) >= 0 and cross2(b, c, p) >= 0 and cross2(c, a, p) >= 0


def ear_clip(poly):
    """Triangulates a simple counter-clockwise polygon; returns index triples."""
    remaining = list(range(len(poly)))
    triangles = []
    while len(remaining) > 3:
        for k in range(len(remaining)):
            i, j, l = remaining[k - 1], remaining[k], remaining[(k + 1) % len(remaining)]
            a, b, c = poly[i], poly[j], poly[l]
            if cross2(a, b, c) <= 0:
                continue  # reflex or degenerate corner
            if any(inside_or_on(poly[m], a, b, c) for m in remaining if m not in (i, j, l)):
                continue
            triangles.append((i, j, l))
            remaining.pop(k)
            break
        else:
            raise RuntimeError("polygon cannot be triangulated (not simple?)")
    triangles.append(tuple(remaining))
    return triangles


def build_mesh():
    """Extrudes the profile along x; returns (vertices, triangles) with outward winding."""
    poly = profile()
    assert signed_area(poly) > 0
    n = len(poly)
    x0, x1 = -LENGTH / 2, LENGTH / 2
    vertices = [(x0, y, z) for y, z in poly] + [(x1, y, z) for y, z in poly]
    triangles = []
    cap = ear_clip(poly)
    # Profile is counter-clockwise seen from +x, so the +x cap keeps the winding, -x flips it.
    triangles += [(n + a, n + b, n + c) for a, b, c in cap]
    triangles += [(a, c, b) for a, b, c in cap]
    for i in range(n):
        j = (i + 1) % n
        # Edge i->j runs counter-clockwise around the profile; outward is to its right.
        triangles += [(i, j, n + j), (i, n + j, n + i)]
    return vertices, triangles


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def check_edges_paired(triangles):
    """Raises unless every directed edge has exactly one opposite twin: a closed, consistently
    wound surface."""
    edges = {}
    for t in triangles:
        for k in range(3):
            e = (t[k], t[(k + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    for (a, b), count in edges.items():
        if count != 1 or edges.get((b, a)) != 1:
            raise RuntimeError(f"edge {a}-{b} is not shared by exactly two opposite triangles")


def check_closed_outward(vertices, triangles):
    check_edges_paired(triangles)
    volume = sum(dot(vertices[a], cross(vertices[b], vertices[c])) for a, b, c in triangles) / 6
    expected = signed_area(profile()) * LENGTH
    if abs(volume - expected) > 1e-6 * expected:
        raise RuntimeError(f"signed volume {volume} differs from {expected}: normals point inwards?")
    return volume


def write_binary_stl(path, vertices, triangles):
    with open(path, "wb") as f:
        header = b"PickingDK demo hat part, mm, scripts/make_hat_part.py"
        f.write(header.ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for a, b, c in triangles:
            pa, pb, pc = vertices[a], vertices[b], vertices[c]
            nrm = cross(sub(pb, pa), sub(pc, pa))
            length = dot(nrm, nrm) ** 0.5
            nrm = tuple(v / length for v in nrm)
            f.write(struct.pack("<12fH", *nrm, *pa, *pb, *pc, 0))


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        root, "resources", "cells", "demo", "models", "part", "hat_part.stl")
    vertices, triangles = build_mesh()
    volume = check_closed_outward(vertices, triangles)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    write_binary_stl(out, vertices, triangles)
    print(f"{out}: {len(triangles)} triangles, closed, volume {volume:.0f} mm^3")


if __name__ == "__main__":
    main()
