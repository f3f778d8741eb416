#!/usr/bin/env python3
"""The two codes step by step on the very same disks (docs/peer-cutting.md, "In lockstep").

A cut's force series cannot say where two codes part: a granular cut is chaotic, so any
difference, a rounding as much as a law, grows into another sequence of slips within
millimetres. The disks can. From one exported ground both codes take N steps of the cut
(N = 1, 10, 100, ...), and their disks' velocities and spins are compared disk by disk. The
yardstick is regolith against itself on the same ground with its positions rounded to 15
significant digits (a change of < 1e-15): two runs of one law part from rounding alone, at the
rate the chaos sets. Where the codes part faster than that, their laws differ in what the
first steps exercise; the cases read regolith's law one piece at a time as LAMMPS does, and the
one that reads it all so (`lammps-exact`) shows whether anything else differs.

  tests/peer/lockstep.py RUN_DIR OUT [--regolith BIN] [--lmp LMP] [--steps 1,10,100,...]
                          [--case NAME=KEY=VALUE;KEY=VALUE | --case NAME ...]   (default: DEFAULT_CASES)

RUN_DIR: a finished cutting run (e.g. of manifests/peer_cutting.toml). Writes OUT/CASE/N/ and
OUT/lockstep.csv; prints the table. Each N is a cut of its own from step 0, so a step count is
read at the end of a run, never in the middle of one.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
LIMITS = 'material.limit_normal="total";material.sliding_cap="spring_and_dashpot"'
# The readings of docs/peer-cutting.md, from ours to LAMMPS's exact one.
DEFAULT_CASES = [
    "same=",
    'lever=material.lever_arm="contact_point"',
    'limit-total=material.limit_normal="total"',
    'cap-total=material.sliding_cap="spring_and_dashpot"',
    f'lammps-law=material.lever_arm="contact_point";{LIMITS}',
    f'lammps-exact=material.lever_arm="lammps_granular";{LIMITS}',
]


def read_data(path):
    """id -> (diameter, x, y, vx, vy, wz) from a LAMMPS data file (atom_style sphere)."""
    atoms, vel, section = {}, {}, None
    for line in Path(path).read_text().splitlines():
        text = line.split("#")[0].strip()
        if text in ("Atoms", "Velocities"):
            section = text
            continue
        if not text:
            continue
        if text[0].isalpha():
            section = None
            continue
        f = text.split()
        if section == "Atoms":
            atoms[int(f[0])] = (float(f[2]), float(f[4]), float(f[5]))
        elif section == "Velocities":
            vel[int(f[0])] = (float(f[1]), float(f[2]), float(f[6]))
    if not atoms or set(atoms) != set(vel):
        sys.exit(f"{path}: no Atoms with Velocities")
    return {i: atoms[i] + vel[i] for i in atoms}


def parting(a, b):
    """How far the disks of b stand from those of a: velocities and spins (as r w) relative to
    a's rms, and the largest position difference over the mean diameter."""
    ids = sorted(set(a) & set(b))
    dv2 = v2 = dw2 = w2 = 0.0
    dx = 0.0
    d_sum = 0.0
    for i in ids:
        d, x, y, vx, vy, w = a[i]
        _, x2, y2, vx2, vy2, w2_ = b[i]
        r = d / 2
        dv2 += (vx - vx2) ** 2 + (vy - vy2) ** 2
        v2 += vx * vx + vy * vy
        dw2 += (r * (w - w2_)) ** 2
        w2 += (r * w) ** 2
        dx = max(dx, math.hypot(x - x2, y - y2))
        d_sum += d
    return {
        "disks": len(ids),
        "missing": len(set(a) ^ set(b)),
        "velocity": math.sqrt(dv2 / v2) if v2 > 0 else float("nan"),
        "spin": math.sqrt(dw2 / w2) if w2 > 0 else float("nan"),
        "position_over_d": dx / (d_sum / len(ids)),
    }


def round_ground(src, dst, digits=15):
    """The data file with every position rounded to `digits` significant digits."""
    out, section = [], None
    for line in Path(src).read_text().splitlines():
        head = line.strip()
        if head.startswith("Atoms") or head.startswith("Velocities"):
            section = head.split()[0]
        elif head and head[0].isalpha():
            section = None
        f = head.split()
        if section == "Atoms" and len(f) >= 6 and not head.startswith("Atoms"):
            f[4] = f"{float(f[4]):.{digits}g}"
            f[5] = f"{float(f[5]):.{digits}g}"
            line = " ".join(f)
        out.append(line)
    Path(dst).write_text("\n".join(out) + "\n")


def cut_vars(path):
    v = {}
    for line in Path(path).read_text().splitlines():
        f = line.split()
        if len(f) >= 4 and f[0] == "variable" and f[2] == "equal":
            try:
                v[f[1]] = float(f[3])
            except ValueError:
                pass
    return v


def run(cmd, log):
    with open(log, "w") as out:
        r = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT)
    if r.returncode:
        sys.exit(f"lockstep: {' '.join(map(str, cmd))} failed (exit {r.returncode}); see {log}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("out")
    ap.add_argument("--regolith", default=str(HERE.parent.parent / "build/bin/regolith"))
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--steps", default="1,10,100,1000,3000,10000")
    ap.add_argument("--case", action="append",
                    help="NAME=KEY=VALUE;KEY=VALUE (both codes), or the NAME of one of DEFAULT_CASES")
    a = ap.parse_args()
    run_dir, out = Path(a.run_dir).resolve(), Path(a.out).resolve()
    params = json.loads((run_dir / "run.json").read_text())["parameters"]
    v, ta = float(params["cutting.speed"]), float(params["cutting.acceleration_time"])
    os.environ.update(OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    rows = []
    known = dict(spec.partition("=")[::2] for spec in DEFAULT_CASES)
    for spec in a.case or DEFAULT_CASES:
        name, eq, sets = spec.partition("=")
        if not eq:  # a case of DEFAULT_CASES by its name
            if name not in known:
                sys.exit(f"lockstep: no case {name!r} (known: {', '.join(known)}; or NAME=KEY=VALUE;...)")
            sets = known[name]
        case_sets = [s for s in sets.split(";") if s]
        probe = out / name / "probe"
        probe.mkdir(parents=True, exist_ok=True)
        if not (probe / "cut.vars").exists():
            run([a.regolith, "peer", "export", run_dir, *sum((["--set", s] for s in case_sets), []), "--out", probe],
                out / name / "probe.log")
        dt = cut_vars(probe / "cut.vars")["dt"]
        for n in [int(s) for s in a.steps.split(",")]:
            d = out / name / str(n)
            # The travel whose duration is n - 1/2 steps: both codes take ceil(duration / dt) = n.
            t = (n - 0.5) * dt
            travel = v * t * t / (2 * ta) if t <= ta else v * (t - ta / 2)
            sets_n = case_sets + [f"cutting.travel={travel:.17g}", f"cutting.energy_at={travel:.17g}"]
            set_args = sum((["--set", s] for s in sets_n), [])
            if not (d / "cut.vars").exists():
                d.mkdir(parents=True, exist_ok=True)
                run([a.regolith, "peer", "export", run_dir, "--ground", probe / "ground.data", *set_args, "--out", d],
                    d / "export.log")
            if int(cut_vars(d / "cut.vars")["steps"]) != n:
                sys.exit(f"{d}/cut.vars: {cut_vars(d / 'cut.vars')['steps']} steps, not {n}")
            if not (d / "lammps_final.data").exists():
                run([a.lmp, "-in", HERE / "in.cutting", "-var", "dir", d, "-log", d / "log.lammps", "-screen", "none"],
                    d / "lammps.out")
            if not (d / "regolith/final.data").exists():
                run([a.regolith, "peer", "cut", run_dir, "--ground", d / "ground.data", *set_args, "--out",
                     d / "regolith", "--threads", "1"], d / "regolith.log")
            if not (d / "rounded/final.data").exists():
                round_ground(d / "ground.data", d / "ground_rounded.data")
                run([a.regolith, "peer", "cut", run_dir, "--ground", d / "ground_rounded.data", *set_args, "--out",
                     d / "rounded", "--threads", "1"], d / "rounded.log")
            ours = read_data(d / "regolith/final.data")
            for other, label in ((d / "lammps_final.data", "lammps"), (d / "rounded/final.data", "rounded")):
                p = parting(ours, read_data(other))
                rows.append({"case": name, "steps": n, "against": label, **p})
                print(f"{name:12s} {n:7d} regolith vs {label:8s} velocity {p['velocity']:.3e}  spin {p['spin']:.3e}  "
                      f"position/d {p['position_over_d']:.3e}  missing {p['missing']}", flush=True)
    with open(out / "lockstep.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"lockstep: {out / 'lockstep.csv'}")


if __name__ == "__main__":
    main()
