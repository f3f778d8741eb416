#!/usr/bin/env bash
# Side-by-side throughput of regolith (its SIMD and its scalar disk–disk kernel) and the LAMMPS
# GRANULAR peer on the same bed, steps and machine, in one run (so the ratios share the
# machine's load). The bed is one regolith makes (bench --generate N), saved for LAMMPS. Usage:
#   tests/bench/compare.sh [N [STEPS]]      (defaults: 25000 20000)
# Needs build/bin/regolith (make) and LAMMPS (apt-get install lammps).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
n=${1:-25000}
steps=${2:-20000}
regolith=$root/build/bin/regolith
command -v lmp >/dev/null || { echo "compare.sh: LAMMPS (lmp) not installed: apt-get install lammps" >&2; exit 2; }
[ -x "$regolith" ] || { echo "compare.sh: build first (make)" >&2; exit 2; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/regolith-compare.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# The bed: generated once (cached under runs/bench-beds), written out for LAMMPS.
bed=$tmp/bed.csv
width=$("$regolith" bench --generate "$n" --bed-cache "$root/runs/bench-beds" --steps 1 --save-bed "$bed" 2>/dev/null |
        sed -n 's/^width=//p')
particles=$(($(wc -l < "$bed") - 1))

declare -A rate rss
run() {  # label, command...
  local label=$1; shift
  local out
  out=$("$@" 2>/dev/null)
  rate[$label]=$(sed -n 's/^particle_steps_per_s=//p' <<<"$out" | tail -n 1)
  rss[$label]=$(sed -n 's/^peak_rss_mb=//p' <<<"$out" | tail -n 1)
  printf '%-32s particle_steps_per_s=%s peak_rss_mb=%s %s\n' "$label" "${rate[$label]}" "${rss[$label]}" \
    "$(sed -n 's/^state_hash=/state_hash=/p' <<<"$out")"
}
bench() { "$regolith" bench --bed "$bed" --width "$width" --steps "$steps" "$@"; }
echo "bed=generated n=$n particles=$particles width=$width steps=$steps host=$(hostname) cpus=$(nproc) date=$(date -u +%FT%TZ)"
# Interleaved so that a change in the machine's load hits both codes alike.
run regolith_terrestrial_1t bench --threads 1 --environment terrestrial
run regolith_terrestrial_1t_scalar bench --threads 1 --environment terrestrial --kernel scalar
run lammps_1p env BED="$bed" XHI="$width" bash "$here/lammps/run_lammps.sh" "$steps" 1
run regolith_terrestrial_2t bench --threads 2 --environment terrestrial
run lammps_2p env BED="$bed" XHI="$width" bash "$here/lammps/run_lammps.sh" "$steps" 2
run regolith_lunar_1t bench --threads 1 --environment lunar
run regolith_lunar_1t_scalar bench --threads 1 --environment lunar --kernel scalar
run regolith_lunar_2t bench --threads 2 --environment lunar
ratio() { python3 -c "print(f'{$1/$2:.2f}')"; }
echo "ratio regolith/lammps, 1 thread vs 1 process: $(ratio "${rate[regolith_terrestrial_1t]}" "${rate[lammps_1p]}")"
echo "ratio regolith/lammps, 2 threads vs 2 MPI processes: $(ratio "${rate[regolith_terrestrial_2t]}" "${rate[lammps_2p]}")"
echo "SIMD / scalar kernel, 1 thread: terrestrial $(ratio "${rate[regolith_terrestrial_1t]}" "${rate[regolith_terrestrial_1t_scalar]}"), lunar $(ratio "${rate[regolith_lunar_1t]}" "${rate[regolith_lunar_1t_scalar]}")"
echo "regolith speed-up 2 threads / 1 thread: terrestrial $(ratio "${rate[regolith_terrestrial_2t]}" "${rate[regolith_terrestrial_1t]}"), lunar $(ratio "${rate[regolith_lunar_2t]}" "${rate[regolith_lunar_1t]}")"
