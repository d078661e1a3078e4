#!/usr/bin/env python3
"""ASCII STL meshes of the lifted-cylinder geometry for LIGGGHTS (scripts/bench/peers/liggghts_protocol.in),
whose primitive walls are unbounded and cannot move:

  tube.stl   the cylinder: an open tube of inner radius 25 mm from z = 0 to 60 mm, N facets around; the
             polygon's vertices lie on a circle of radius 25 mm / cos(pi/N), so its faces' midlines are at
             25 mm (N = 256: the faces are flat to 0.9 um against a sphere, below the resting wall overlap)
  base.stl   the base: a disk of radius 65 mm in the plane z = 0, a fan of N triangles (vertices at 65 mm)

usage: protocol_meshes.py OUTDIR [--segments 256]
"""
import argparse
import math
import os

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--segments", type=int, default=256)
ap.add_argument("--cylinder-radius", type=float, default=0.025)
ap.add_argument("--cylinder-height", type=float, default=0.06)
ap.add_argument("--base-radius", type=float, default=0.065)
a = ap.parse_args()
n = a.segments


def write(name, triangles):
    with open(os.path.join(a.outdir, name), "w") as f:
        f.write(f"solid {name}\n")
        for p, q, r in triangles:
            u = [q[i] - p[i] for i in range(3)]
            v = [r[i] - p[i] for i in range(3)]
            c = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            l = math.sqrt(sum(x * x for x in c))
            f.write("facet normal {:.9g} {:.9g} {:.9g}\n outer loop\n".format(*(x / l for x in c)))
            for w in (p, q, r):
                f.write("  vertex {:.12g} {:.12g} {:.12g}\n".format(*w))
            f.write(" endloop\nendfacet\n")
        f.write(f"endsolid {name}\n")


rv = a.cylinder_radius / math.cos(math.pi / n)
ring = [(rv * math.cos(2 * math.pi * k / n), rv * math.sin(2 * math.pi * k / n)) for k in range(n)]
h = a.cylinder_height
tube = []
for k in range(n):
    (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
    tube.append(((x0, y0, 0.0), (x1, y1, 0.0), (x1, y1, h)))
    tube.append(((x0, y0, 0.0), (x1, y1, h), (x0, y0, h)))
write("tube.stl", tube)
rb = a.base_radius
disk = [((0.0, 0.0, 0.0), (rb * math.cos(2 * math.pi * k / n), rb * math.sin(2 * math.pi * k / n), 0.0),
         (rb * math.cos(2 * math.pi * (k + 1) / n), rb * math.sin(2 * math.pi * (k + 1) / n), 0.0)) for k in range(n)]
write("base.stl", disk)
print(len(tube), len(disk))
