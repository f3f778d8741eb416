#!/usr/bin/env bash
# make peer-cutting's pipeline on a tiny ground (tests/peer/data/tiny_peer.toml), cases "same",
# "nudge-1" and "thick-blade": the study, the export, both codes' cuts, a nudged cut, LAMMPS's cut
# with a thicker blade block and the report. Known answers: at the first row, before anything has
# moved, the two codes see the very same overlaps, so the blade's F_x, F_y and moment about the
# tip agree to rounding, and the nudged cut's first row is the same cut's, and so is the thick
# block's (only its right face touches the disks at the start), whose left face LAMMPS drew at
# x = -20 x the export's thickness; the report sets regolith's two cuts (n = 2) beside LAMMPS's;
# and in lockstep, read exactly as LAMMPS, the two codes' disks part after 1 and 30 steps no more
# than regolith's own do under a 1e-15 change of their positions. Exits 77 (skipped) without
# LAMMPS.
#   peer_smoke.sh REGOLITH
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
command -v "${LMP:-lmp}" >/dev/null || { echo "peer_smoke: no LAMMPS; skipped"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
MANIFEST="$here/data/tiny_peer.toml" CASES="same nudge-1 thick-blade" "$here/peer_cutting.sh" "$1" "$tmp" 1 >"$tmp/log" 2>&1 ||
  { tail -n 30 "$tmp/log"; exit 1; }
d=$(ls -d "$tmp"/peer/g*/same)
for f in "$d/regolith/result.json" "$d/lammps/result.json" "$tmp/peer/ratios.csv" "$tmp/peer/comparison.csv" \
  "$tmp/peer/peer_cutting.png" "$tmp/peer/peer_cutting.md" "$tmp/peer/spread.csv" "${d%/same}/nudge-1/regolith/result.json"; do
  [ -s "$f" ] || { echo "peer_smoke: $f missing"; exit 1; }
done
python3 - "$d/regolith/series.csv" "$d/lammps/series.csv" "${d%/same}/nudge-1/regolith/series.csv" "$tmp/peer/spread.csv" \
  "${d%/same}/thick-blade" <<'PY'
import csv, re, sys
a, b, n = (next(csv.DictReader(open(p))) for p in sys.argv[1:4])
if a != n:
    sys.exit(f"peer_smoke: the nudged cut's first row is not the same cut's: {n} against {a}")
thick = sys.argv[5]
t = next(csv.DictReader(open(thick + "/lammps/series.csv")))
if t != b:
    sys.exit(f"peer_smoke: the thick blade's first row is not the thin one's: {t} against {b}")
thin = float(re.search(r"^variable blade_thickness equal (\S+)", open(thick + "/cut.vars").read(), re.M).group(1))
drawn = [float(x) for x in re.findall(r"^region\s+blade block ([-+.0-9e]+) ", open(thick + "/log.lammps").read(), re.M)]
if not drawn or abs(drawn[-1] + 20 * thin) > 1e-9 * thin:
    sys.exit(f"peer_smoke: the thick blade's left face should be at -20 x {thin}: LAMMPS drew {drawn}")
spread = list(csv.DictReader(open(sys.argv[4])))
if not spread or any(r["regolith_n"] != "2" for r in spread):
    sys.exit(f"peer_smoke: spread.csv should hold regolith's 2 cuts per value: {spread}")
for c in ("fx_N_per_m", "fy_N_per_m", "moment_tip_Nm_per_m", "blade_contacts"):
    x, y = float(a[c]), float(b[c])
    if abs(x - y) > 1e-9 * max(abs(x), abs(y), 1e-12):
        sys.exit(f"peer_smoke: first row {c}: regolith {x!r}, LAMMPS {y!r}")
if float(a["fx_N_per_m"]) <= 0:
    sys.exit("peer_smoke: the blade touches nothing at the start; the test checks nothing")
print("peer_smoke: first rows agree:", {c: a[c] for c in ("fx_N_per_m", "fy_N_per_m", "moment_tip_Nm_per_m", "blade_contacts")})
PY
grep -q "| 1 g | same |" "$tmp/peer/peer_cutting.md" || { echo "peer_smoke: no ratio row in the report"; exit 1; }
# In lockstep (tests/peer/lockstep.py): read exactly as LAMMPS, regolith's disks stay LAMMPS's
# to rounding over the first steps; read by default they part at once (the two readings differ
# where a contact's dashpot outweighs its spring).
"$here/lockstep.py" "${d%/same}/study" "$tmp/lockstep" --regolith "$1" --steps 1,30 \
  --case lammps-exact --case same >"$tmp/lockstep.log" 2>&1 || { tail -n 20 "$tmp/lockstep.log"; exit 1; }
python3 - "$tmp/lockstep/lockstep.csv" <<'PY'
import csv, sys
# The yardstick: regolith against itself with its positions rounded to 15 digits (< 1e-15).
table = {(r["case"], r["steps"], r["against"]): max(float(r["velocity"]), float(r["spin"]))
         for r in csv.DictReader(open(sys.argv[1]))}
for (case, steps, against), apart in table.items():
    if against != "lammps":
        continue
    itself = table[(case, steps, "rounded")]
    if case == "lammps-exact" and not (apart <= itself and apart < 1e-8):
        sys.exit(f"peer_smoke: read as LAMMPS, the codes part by {apart:.3g} after {steps} steps, "
                 f"regolith from itself by {itself:.3g}")
    if case == "same" and not apart > 100 * itself:
        sys.exit(f"peer_smoke: read by default, the codes should part: {apart:.3g} after {steps} steps")
print("peer_smoke: lockstep (case, steps, with LAMMPS, with itself):",
      [(c, n, table[(c, n, "lammps")], table[(c, n, "rounded")]) for (c, n, a) in table if a == "lammps"])
PY
echo "peer_smoke: ok"
