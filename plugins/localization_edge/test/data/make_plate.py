#!/usr/bin/env python3
"""Writes the thin test plate of the EdgeMatchingLocalization tests: a closed box of
150 x 80 x 3 mm centred at the origin (binary STL, millimetres, outward winding).

    python3 plugins/localization_edge/test/data/make_plate.py
"""
import pathlib
import struct

SIZE = (150.0, 80.0, 3.0)


def box_triangles(size):
    hx, hy, hz = (s / 2 for s in size)
    v = [(x, y, z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    # Each face as two triangles, counter-clockwise seen from outside.
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    for a, b, c, d in quads:
        yield v[a], v[b], v[c]
        yield v[a], v[c], v[d]


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length for x in n)


def main():
    tris = list(box_triangles(SIZE))
    out = pathlib.Path(__file__).with_name("plate_150x80x3.stl")
    header = b"PickingDK test plate 150x80x3 mm, make_plate.py".ljust(80, b" ")
    with open(out, "wb") as f:
        f.write(header)
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            f.write(struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0))
    print(out)


if __name__ == "__main__":
    main()
