#!/usr/bin/env python3
"""soildem --dump-fill packing (x y z radius per line, SI, '#' comment first) -> LAMMPS/LIGGGHTS data file.

atom_style sphere (LAMMPS) and atom_style granular (LIGGGHTS) read the same Atoms line:
    atom-ID atom-type diameter density x y z
Every particle is type 1. --types 2 declares a second (unused) type, which LIGGGHTS needs for the
material of its primitive walls. The box is fixed (boundary f f f) and encloses the base disk.

usage: fill_to_data.py FILL.txt OUT.data [--density 2650] [--types 1|2]
       [--box-radius 0.07] [--box-top 0.10] [--box-bottom -0.01]
"""
import argparse

ap = argparse.ArgumentParser()
ap.add_argument("fill")
ap.add_argument("out")
ap.add_argument("--density", type=float, default=2650.0)
ap.add_argument("--types", type=int, default=1, choices=(1, 2))
ap.add_argument("--box-radius", type=float, default=0.07, help="half-width of the box in x and y [m]")
ap.add_argument("--box-top", type=float, default=0.10, help="top of the box [m]")
ap.add_argument("--box-bottom", type=float, default=-0.01,
                help="bottom of the box [m]: a particle that falls below it is lost (the protocol's floor)")
a = ap.parse_args()

rows = []
with open(a.fill) as f:
    for line in f:
        if line.startswith("#") or not line.strip():
            continue
        x, y, z, r = map(float, line.split())
        rows.append((x, y, z, r))

b, top, bottom = a.box_radius, a.box_top, a.box_bottom
with open(a.out, "w") as o:
    o.write(f"soildem fill {a.fill}: {len(rows)} spheres\n\n")
    o.write(f"{len(rows)} atoms\n{a.types} atom types\n\n")
    o.write(f"{-b} {b} xlo xhi\n{-b} {b} ylo yhi\n{bottom} {top} zlo zhi\n\nAtoms\n\n")
    for i, (x, y, z, r) in enumerate(rows, 1):
        o.write(f"{i} 1 {2 * r!r} {a.density!r} {x!r} {y!r} {z!r}\n")
print(len(rows))
