#!/usr/bin/env python3
"""Convert a regolith bed CSV (id,x,y,radius in metres) to a LAMMPS data file.

atom_style sphere, 2D (z = 0, thin periodic z slab). Data-file columns:
    atom-ID atom-type diameter density x y z
The density column is written as the solid density (default 2600 kg/m^3);
in.bed25k then overrides the masses with `set type 1 density/disc 2600`, so
the disc mass is rho*pi*r^2 (unit thickness) whatever LAMMPS version does with
the data-file density in 2D.

Usage: bed_to_lammps.py BED.csv OUT.data [--density 2600] [--xlo 0 --xhi 0.5]
       [--ylo 0 --yhi Y]   (Y defaults to 2 x the bed top)
Prints `particles=N` and the box on stdout.
"""
import argparse
import csv
import sys


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("out")
    ap.add_argument("--density", type=float, default=2600.0)
    ap.add_argument("--xlo", type=float, default=0.0)
    ap.add_argument("--xhi", type=float, default=0.5)
    ap.add_argument("--ylo", type=float, default=0.0)
    ap.add_argument("--yhi", type=float, default=None)
    ap.add_argument("--zhalf", type=float, default=None,
                    help="half thickness of the periodic z slab (default: max radius)")
    a = ap.parse_args(argv)

    rows = []
    with open(a.csv, newline="") as f:
        rd = csv.DictReader(f)
        need = {"id", "x", "y", "radius"}
        if not need.issubset(rd.fieldnames or []):
            sys.exit(f"{a.csv}: header must contain {sorted(need)}, got {rd.fieldnames}")
        for r in rd:
            rows.append((int(r["id"]), float(r["x"]), float(r["y"]), float(r["radius"])))
    if not rows:
        sys.exit(f"{a.csv}: no particles")

    rmax = max(r for _, _, _, r in rows)
    ytop = max(y + r for _, _, y, r in rows)
    yhi = a.yhi if a.yhi is not None else 2.0 * ytop
    zh = a.zhalf if a.zhalf is not None else rmax
    for pid, x, y, r in rows:
        if not (a.xlo <= x <= a.xhi and a.ylo <= y <= yhi):
            sys.exit(f"particle {pid} at ({x},{y}) outside the box")

    with open(a.out, "w") as o:
        o.write(f"regolith bed {a.csv} -> LAMMPS atom_style sphere (2D)\n\n")
        o.write(f"{len(rows)} atoms\n1 atom types\n\n")
        o.write(f"{a.xlo:.17g} {a.xhi:.17g} xlo xhi\n")
        o.write(f"{a.ylo:.17g} {yhi:.17g} ylo yhi\n")
        o.write(f"{-zh:.17g} {zh:.17g} zlo zhi\n\n")
        o.write("Atoms # sphere\n\n")
        shift = 1 if min(pid for pid, _, _, _ in rows) == 0 else 0  # LAMMPS ids start at 1
        for pid, x, y, r in rows:
            o.write(f"{pid + shift} 1 {2.0 * r:.17g} {a.density:.17g} {x:.17g} {y:.17g} 0\n")
    print(f"particles={len(rows)}")
    print(f"box=[{a.xlo},{a.xhi}]x[{a.ylo},{yhi:.6g}] rmax={rmax:.6g} ytop={ytop:.6g}")


if __name__ == "__main__":
    main()
