#!/usr/bin/env python3
"""Writes the CAD example cavities of assets/meshes/ (plain Python 3, standard library only).

Each cavity is a prism: a simple polygon extruded along one axis. The side walls are two triangles per
polygon edge and the two end caps are ear-clipped from the polygon's own vertices (no extra points), so every
edge is shared by exactly two triangles: closed and watertight. Coordinates are in mm and the normals point
out of the cavity, the way a CAD tool exports the cavity modelled as a solid; pdamp's import flips them into
the cavity and says so (docs/meshes.md).

    python3 scripts/make-example-meshes.py [OUT_DIR]      (default: assets/meshes beside this script)

Re-running it reproduces the committed files byte for byte.
"""

import math
import os
import struct
import sys


def signed_area(poly):
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]))


def cross2(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def inside_triangle(p, a, b, c):
    # Closed test: a reflex vertex lying on an ear's edge must block the ear as well.
    return cross2(a, b, p) >= 0 and cross2(b, c, p) >= 0 and cross2(c, a, p) >= 0


def ear_clip(poly):
    """Triangles (index triples, counter-clockwise) of a simple counter-clockwise polygon."""
    assert signed_area(poly) > 0, "polygon must be counter-clockwise"
    left = list(range(len(poly)))
    out = []
    while len(left) > 3:
        for k in range(len(left)):
            i, j, m = left[k - 1], left[k], left[(k + 1) % len(left)]
            a, b, c = poly[i], poly[j], poly[m]
            if cross2(a, b, c) <= 0:
                continue  # reflex or straight: not an ear
            others = [poly[q] for q in left if q not in (i, j, m)]
            if any(inside_triangle(p, a, b, c) for p in others):
                continue
            out.append((i, j, m))
            del left[k]
            break
        else:
            raise ValueError("no ear found: the polygon is not simple")
    out.append(tuple(left))
    return out


def extrude(poly, length, axis):
    """Triangles (three 3-D points each, normals out of the solid) of the prism over a counter-clockwise
    polygon in the plane across `axis`, from -length/2 to +length/2 along it, centred on the origin.
    The polygon's (u, v) are the coordinates along axes (axis + 1) % 3 and (axis + 2) % 3, so that
    u x v = axis and counter-clockwise in (u, v) faces +axis."""
    def point(uv, w):
        p = [0.0, 0.0, 0.0]
        p[(axis + 1) % 3], p[(axis + 2) % 3], p[axis] = uv[0], uv[1], w
        return tuple(p)

    lo, hi = -0.5 * length, 0.5 * length
    tris = []
    for i, j, m in ear_clip(poly):
        tris.append((point(poly[i], hi), point(poly[j], hi), point(poly[m], hi)))  # top cap faces +axis
        tris.append((point(poly[i], lo), point(poly[m], lo), point(poly[j], lo)))  # bottom cap faces -axis
    n = len(poly)
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        # Walking counter-clockwise, the outside is on the right: (a_lo, b_lo, b_hi) faces outwards.
        tris.append((point(a, lo), point(b, lo), point(b, hi)))
        tris.append((point(a, lo), point(b, hi), point(a, hi)))
    return tris


def normal(t):
    a, b, c = t
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    s = math.sqrt(sum(x * x for x in n))
    return [x / s for x in n]


def volume(tris):
    # Divergence theorem: positive for normals out of the solid.
    return sum(
        a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0])
        for a, b, c in tris
    ) / 6.0


def check_closed(tris):
    """Every undirected edge in exactly two triangles, once in each direction (closed, consistently wound)."""
    directed = {}
    for t in tris:
        for k in range(3):
            e = (t[k], t[(k + 1) % 3])
            directed[e] = directed.get(e, 0) + 1
    for (a, b), count in directed.items():
        assert count == 1 and directed.get((b, a)) == 1, "open or inconsistent edge %s-%s" % (a, b)


def fmt(x):
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s


def write_ascii(path, name, tris):
    with open(path, "w", newline="\n") as f:
        f.write("solid %s\n" % name)
        for t in tris:
            f.write("  facet normal %s\n    outer loop\n" % " ".join(fmt(x) for x in normal(t)))
            for p in t:
                f.write("      vertex %s\n" % " ".join(fmt(x) for x in p))
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def write_binary(path, name, tris):
    header = ("%s, mm, normals out of the cavity solid" % name).encode("ascii")
    assert not header.startswith(b"solid"), "a binary STL header must not start with 'solid'"
    with open(path, "wb") as f:
        f.write(header.ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", *normal(t)))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(struct.pack("<H", 0))


def hexagon(across_flats):
    """Regular hexagon with two flats across the first polygon axis (u = +-across_flats / 2)."""
    r = across_flats / math.sqrt(3.0)  # circumradius
    return [(r * math.cos(math.radians(30 + 60 * k)), r * math.sin(math.radians(30 + 60 * k))) for k in range(6)]


def ribbed_pocket(length, height, rib_thickness, rib_height):
    """Cross-section (u along the pocket's length, v up) of a rectangular pocket with a rib rising from the
    middle of its floor: the bed has to climb over the rib to slosh from one bay to the other."""
    a, h, t = 0.5 * length, 0.5 * height, 0.5 * rib_thickness
    top_of_rib = -h + rib_height
    return [(-a, -h), (-t, -h), (-t, top_of_rib), (t, top_of_rib), (t, -h), (a, -h), (a, h), (-a, h)]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.normpath(os.path.join(here, os.pardir, "assets", "meshes"))
    os.makedirs(out, exist_ok=True)
    # Hexagonal pocket, axis along z (as drilled from the top), flats facing +-x: across flats 40 mm, 40 mm deep.
    hexagonal = extrude(hexagon(40.0), 40.0, axis=2)
    # Ribbed pocket, 60 mm long along x, 30 mm wide (y), 30 mm high (z); a 4 mm rib 10 mm high across the
    # floor at x = 0. Extruded along y, whose polygon coordinates (u, v) are (z, x): drawn in (x, z), swapped.
    section = [(z, x) for x, z in ribbed_pocket(60.0, 30.0, 4.0, 10.0)]
    if signed_area(section) < 0:
        section.reverse()
    ribbed = extrude(section, 30.0, axis=1)
    meshes = [
        ("hex_prism_af40_l40_mm.stl", "hex_prism_af40_l40", hexagonal, write_ascii),
        ("ribbed_pocket_60x30x30_mm.stl", "ribbed_pocket_60x30x30", ribbed, write_binary),
    ]
    for filename, name, tris, writer in meshes:
        check_closed(tris)
        path = os.path.join(out, filename)
        writer(path, name, tris)
        print("%s: %d triangles, volume %.1f mm^3" % (path, len(tris), volume(tris)))


if __name__ == "__main__":
    main()
