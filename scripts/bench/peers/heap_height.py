#!/usr/bin/env python3
"""The heap height and angle of a peer code's final particles, as soildem measures them (repose/measure.cpp,
heap_height): H = the highest top z + r of the particles whose centre lies within d of the axis
(hypot(x, y) <= d), phi = atan(2 H / D). Every particle in the file counts (the peers' cylinder has been
taken away, or the caller says where its bottom is: particles at or above it are carried, not heap).

Reads a LAMMPS/LIGGGHTS 'custom' dump whose columns include x y z and a radius column (radius or c_rad),
last snapshot. Prints JSON: heap_height_m, angle_height_deg, particles, particles_near_axis.

usage: heap_height.py DUMP [--d 0.005] [--base-diameter 0.13] [--cylinder-bottom Z]
"""
import argparse
import json
import math

ap = argparse.ArgumentParser()
ap.add_argument("dump")
ap.add_argument("--d", type=float, default=5e-3, help="particle diameter d [m] (soildem: the mean diameter)")
ap.add_argument("--base-diameter", type=float, default=0.13, help="D [m]")
ap.add_argument("--cylinder-bottom", type=float, default=None, help="a cylinder still present: its bottom [m]")
a = ap.parse_args()

rows, cols = [], None
with open(a.dump) as f:
    lines = f.read().splitlines()
i = 0
while i < len(lines):  # keep the last snapshot
    if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
        n = int(lines[i + 1])
    if lines[i].startswith("ITEM: ATOMS"):
        cols = lines[i].split()[2:]
        rows = [l.split() for l in lines[i + 1:i + 1 + n]]
        i += n
    i += 1
if cols is None:
    raise SystemExit(f"{a.dump}: no ITEM: ATOMS section")
ix, iy, iz = cols.index("x"), cols.index("y"), cols.index("z")
ir = next(cols.index(c) for c in ("radius", "c_rad") if c in cols)
h, near = 0.0, 0
for r in rows:
    x, y, z, rad = float(r[ix]), float(r[iy]), float(r[iz]), float(r[ir])
    if a.cylinder_bottom is not None and z >= a.cylinder_bottom:
        continue
    if math.hypot(x, y) <= a.d:
        near += 1
        h = max(h, z + rad)
print(json.dumps({"heap_height_m": h, "angle_height_deg": math.degrees(math.atan(2 * h / a.base_diameter)),
                  "particles": len(rows), "particles_near_axis": near}))
