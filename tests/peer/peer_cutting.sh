#!/usr/bin/env bash
# The cutting test in regolith and in LAMMPS on the very same disks (make peer-cutting,
# docs/peer-cutting.md). Resumable: every cut that has its result is kept.
#   tests/peer/peer_cutting.sh [REGOLITH [OUT [JOBS]]]
#     REGOLITH  default build/bin/regolith;  OUT  default build/peer-cutting;  JOBS  cuts at once (2)
#   env: MANIFEST (default manifests/peer_cutting.toml), LMP (default lmp), CASES (default all:
#        "same lever limit-total cap-total lammps-law lammps-exact no-rolling no-clamp pour
#        thick-blade", and nudge-K, lammps-exact-nudge-K and lammps-nudge-K for K = 1..6),
#        GRAVITIES (the runs' run.gravity values to cut, space-separated, as %g writes them:
#        "0.1667 5"; default every run's)
# Per run of the manifest (one per gravity), in OUT/peer/g<gravity>/:
#   study       the study's own cut, on its consolidated ground (contact history kept)
#   same        both codes on the exported ground (ground.data: no contact history)
#   lever       regolith with lever_arm = contact_point (LAMMPS's torque arm r - delta/2)
#   limit-total regolith with limit_normal = total (LAMMPS's Fncrit: spring + dashpot)
#   cap-total   regolith with sliding_cap = spring_and_dashpot (LAMMPS's linear_history cap)
#   lammps-law  regolith with all three of LAMMPS's readings at once
#   lammps-exact  regolith read exactly as LAMMPS (lever_arm = lammps_granular and the two limits):
#               the two codes step in lockstep to rounding (tests/peer/lockstep.py)
#   lammps-exact-nudge-1..6  lammps-exact with the blade speed nudged as nudge-1..6
#   lammps-nudge-1..6  LAMMPS with the blade speed nudged as nudge-1..6 (regolith's cut is that
#               case's): LAMMPS's own spread
#   thick-blade LAMMPS's blade block 20 x as thick (the smallest disk's radius against 0.05 of it)
#               (regolith's cut is case same's): how much the block's shape moves LAMMPS's cut
#   no-rolling  both codes without rolling resistance (beta = 0)
#   no-clamp    both codes without the clamp F_n >= 0
#   pour        both codes on LAMMPS's own poured packing (tests/peer/in.pour)
#   nudge-1..6  regolith on the exported ground with the blade speed x (1 + 2e-9), x (1 - 2e-9),
#               x (1 + 1e-6), x (1 - 1e-6), x (1 + 5e-9), x (1 - 5e-9): how far the cut parts from
#               itself (chaos), beside LAMMPS's `same`
# then `regolith peer-report OUT/peer`: comparison.csv, ratios.csv, packing.csv, the figure and
# peer_cutting.md. Exits 77 (skipped) without LAMMPS.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
regolith=$(realpath "${1:-$root/build/bin/regolith}")
out=$(realpath -m "${2:-$root/build/peer-cutting}")
jobs=${3:-2}
manifest=${MANIFEST:-$root/manifests/peer_cutting.toml}
lmp=${LMP:-lmp}
cases=${CASES:-same lever limit-total cap-total lammps-law lammps-exact no-rolling no-clamp pour thick-blade $(for k in 1 2 3 4 5 6; do echo nudge-$k lammps-exact-nudge-$k lammps-nudge-$k; done)}
if ! command -v "$lmp" >/dev/null; then
  echo "peer-cutting: LAMMPS ($lmp) is not installed (apt-get install lammps); skipped" >&2
  exit 77
fi
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out/peer"
echo "peer-cutting: the study ($manifest) into $out"
"$regolith" run "$manifest" --out "$out" --jobs "$jobs" --threads 1
study=$(python3 -c 'import sys,tomllib; print(tomllib.load(open(sys.argv[1],"rb"))["study"]["name"])' "$manifest")

set_of() {  # the parameter overrides of a case, ';' between two (regolith --set, and LAMMPS's cut.vars); $2 the run
  case $1 in
    lever) echo 'material.lever_arm="contact_point"' ;;
    limit-total) echo 'material.limit_normal="total"' ;;
    cap-total) echo 'material.sliding_cap="spring_and_dashpot"' ;;
    lammps-law) echo "$(set_of lever);$(set_of limit-total);$(set_of cap-total)" ;;
    lammps-exact) echo "material.lever_arm=\"lammps_granular\";$(set_of limit-total);$(set_of cap-total)" ;;
    lammps-exact-nudge-*) echo "$(set_of lammps-exact "$2");$(set_of "${1#lammps-exact-}" "$2")" ;;
    lammps-nudge-*) set_of "${1#lammps-}" "$2" ;;
    no-rolling) echo 'material.rolling_beta=0' ;;
    no-clamp) echo 'material.damping_clamp=false' ;;
    nudge-*)
      python3 -c 'import json,sys; v=json.load(open(sys.argv[1]))["parameters"]["cutting.speed"]
f={"nudge-1":1+2e-9,"nudge-2":1-2e-9,"nudge-3":1+1e-6,"nudge-4":1-1e-6,"nudge-5":1+5e-9,"nudge-6":1-5e-9}[sys.argv[2]]
print("cutting.speed=%.10g" % (v*f))' "$2/run.json" "$1" ;;
  esac
}
regolith_twin() {  # a case whose regolith cut is another case's (the same overrides): that case
  case $1 in lammps-nudge-*) echo "${1#lammps-}" ;; thick-blade) echo same ;; esac
}
lammps_only_vars() {  # LAMMPS variables a case sets beyond the export's (appended to its cut.vars; a later
  # definition of an equal-style variable replaces the first)
  case $1 in thick-blade) echo 'variable blade_thickness equal 20*${blade_thickness}  # case thick-blade: 20 x the export'"'"'s (r_min)' ;; esac
}
own_reading() {  # regolith read LAMMPS's way (or nudged): LAMMPS's cut is case same's
  case $1 in lever | limit-total | cap-total | lammps-law | lammps-exact* | nudge-*) return 0 ;; *) return 1 ;; esac
}
set_args() {  # --set KEY=VALUE for each override of a case
  local IFS=';' a
  for a in $1; do printf -- '--set\n%s\n' "$a"; done
}
describe() {  # one CSV field: no commas
  describe_case "$@" | tr ',' ';'
}
describe_case() {
  case $1 in
    study) echo "regolith's own cut of the study run: its consolidated ground with the contact history" ;;
    same) echo "both codes on the exported ground (a LAMMPS data file: no contact history); the law as mapped" ;;
    lever) echo "regolith's tangential velocity and torques at the contact point r - delta/2 (LAMMPS's torque arm)" ;;
    limit-total) echo "regolith's sliding and rolling limits on spring + dashpot, as LAMMPS's Fncrit (material.limit_normal = total)" ;;
    cap-total) echo "regolith's Coulomb limit on spring + dashpot together, as LAMMPS's linear_history (material.sliding_cap = spring_and_dashpot)" ;;
    lammps-law) echo "regolith with LAMMPS's three readings at once: contact-point arms; limits on the total normal force; spring + dashpot capped" ;;
    lammps-exact) echo "regolith read exactly as LAMMPS GRANULAR: velocity on the rims, pair torques at the contact point, wall torques on the rim; limits on the total normal force; spring + dashpot capped (in lockstep with LAMMPS to rounding: tests/peer/lockstep.py)" ;;
    lammps-exact-nudge-*) echo "case lammps-exact with the blade speed nudged ($(set_of "${1#lammps-exact-}" "$2")): that reading's own chaotic spread" ;;
    lammps-nudge-*) echo "LAMMPS with the blade speed nudged ($(set_of "$1" "$2"); regolith's cut is case ${1#lammps-}'s): LAMMPS's own chaotic spread" ;;
    thick-blade) echo "LAMMPS's blade block 20 x thicker (the smallest disk's radius; the export's is 0.05 of it; regolith's cut is case same's): how much the block's shape moves LAMMPS's cut" ;;
    no-rolling) echo "both codes without rolling resistance (material.rolling_beta = 0)" ;;
    no-clamp) echo "both codes without the clamp of the normal force at >= 0" ;;
    pour) echo "both codes on LAMMPS's own packing: poured frictionless then settled with the law (tests/peer/in.pour)" ;;
    nudge-*) echo "regolith on the exported ground with the blade speed nudged ($(set_of "$1" "$2")): the cut's own chaotic spread" ;;
  esac
}
has() { [[ " $cases " == *" $1 "* ]]; }

# Stage 1, serial and quick: exports, the pours (LAMMPS), the job list.
jobfile="$out/peer/jobs.txt" reducefile="$out/peer/reduce.txt"
: >"$jobfile"
: >"$reducefile"
echo "gravity,case,code,dir,description" >"$out/peer/cases.csv.partial"
for run in "$out/$study"/*/; do
  run=${run%/}
  [ -f "$run/result.json" ] || continue
  g=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["parameters"]["run.gravity"])' "$run/run.json")
  [ -z "${GRAVITIES:-}" ] || [[ " $GRAVITIES " == *" $(printf %g "$g") "* ]] || continue
  d="$out/peer/g$g"
  mkdir -p "$d"
  ln -sfn "$run" "$d/study"
  echo "$g,study,regolith,g$g/study,$(describe study)" >>"$out/peer/cases.csv.partial"
  printf '%s\t%s\n' "$run" "$run" >>"$reducefile"
  [ -f "$d/same/ground.data" ] || "$regolith" peer export "$run" --out "$d/same"
  for c in $cases; do
    dir="$d/$c"
    ground="$d/same/ground.data"
    sets=()
    s=$(set_of "$c" "$run")
    [ -n "$s" ] && mapfile -t sets < <(set_args "$s")
    if [ "$c" = pour ]; then
      if [ ! -f "$d/pour.data" ]; then
        echo "peer-cutting: LAMMPS pours g = $g"
        (cd "$d/same" && "$lmp" -in "$here/in.pour" -var dir "$d/same" -var out "$d/pour.data.partial" \
          -log "$d/pour.log" -screen none) && mv "$d/pour.data.partial" "$d/pour.data"
      fi
      ground="$d/pour.data"
    fi
    if ! own_reading "$c" && [ ! -f "$dir/cut.vars" ]; then
      "$regolith" peer export "$run" --ground "$ground" "${sets[@]}" --out "$dir"
    fi
    extra=$(lammps_only_vars "$c")
    if [ -n "$extra" ] && ! grep -qxF "$extra" "$dir/cut.vars"; then echo "$extra" >>"$dir/cut.vars"; fi
    mkdir -p "$dir"
    twin=$(regolith_twin "$c")
    if [ -n "$twin" ]; then  # regolith's cut is the twin case's own (run there)
      echo "$g,$c,regolith,g$g/$twin/regolith,$(describe "$c" "$run")" >>"$out/peer/cases.csv.partial"
    else
      echo "$g,$c,regolith,g$g/$c/regolith,$(describe "$c" "$run")" >>"$out/peer/cases.csv.partial"
      [ -f "$dir/regolith/result.json" ] ||
        printf 'regolith\t%s\t%s\t%s\t%s\n' "$run" "$ground" "$dir/regolith" "${s:-}" >>"$jobfile"
      printf '%s\t%s\n' "$run" "$dir/regolith" >>"$reducefile"
    fi
    if own_reading "$c"; then  # LAMMPS's reading is its own: the same cut as case same
      echo "$g,$c,lammps,g$g/same/lammps,$(describe "$c" "$run")" >>"$out/peer/cases.csv.partial"
    else
      echo "$g,$c,lammps,g$g/$c/lammps,$(describe "$c" "$run")" >>"$out/peer/cases.csv.partial"
      [ -f "$dir/lammps/result.json" ] || printf 'lammps\t%s\t%s\t%s\t\n' "$run" "$dir" "$dir/lammps" >>"$jobfile"
      printf '%s\t%s\n' "$run" "$dir/lammps" >>"$reducefile"
    fi
  done
done
mv "$out/peer/cases.csv.partial" "$out/peer/cases.csv"

# Stage 2: the cuts, JOBS at once, LAMMPS's first (the longer).
one_cut() {
  local code=$1 run=$2 from=$3 dest=$4 set=$5
  if [ "$code" = regolith ]; then
    rm -rf "$dest"
    local sets=()
    [ -n "$set" ] && mapfile -t sets < <(set_args "$set")
    "$regolith" peer cut "$run" --ground "$from" "${sets[@]}" --out "$dest" --threads 1 >"$dest.log" 2>&1
  else
    "$lmp" -in "$here/in.cutting" -var dir "$from" -var out "$from/lammps_series.partial.csv" \
      -log "$from/log.lammps" -screen none
    "$regolith" peer lammps-series "$run" "$from/lammps_series.partial.csv" --out "$dest"
    mv "$from/lammps_series.partial.csv" "$from/lammps_series.csv"
  fi
  echo "peer-cutting: $code $dest done"
}
n=$(wc -l <"$jobfile")
echo "peer-cutting: $n cut(s) to run, $jobs at a time"
failed=0 running=0
while IFS=$'\t' read -r code run from dest set; do
  one_cut "$code" "$run" "$from" "$dest" "$set" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || failed=$((failed + 1))
    running=$((running - 1))
  fi
done < <(sort "$jobfile")  # "lammps" sorts before "regolith"
while [ "$running" -gt 0 ]; do
  wait -n || failed=$((failed + 1))
  running=$((running - 1))
done
[ "$failed" = 0 ] || { echo "peer-cutting: $failed cut(s) failed (their logs are beside them)" >&2; exit 1; }
# Stage 3: every cut, old or new, read by this binary's reduction of a series (cuts made by an
# older one keep their series; only result.json's reductions can change).
while IFS=$'\t' read -r run dir; do
  "$regolith" peer reduce-again "$run" "$dir"
done <"$reducefile"
"$regolith" peer-report "$out/peer"
echo "peer-cutting: report in $out/peer/peer_cutting.md"
