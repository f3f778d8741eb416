#!/usr/bin/env bash
# LAMMPS peer benchmark on a bed CSV (id,x,y,radius), as `regolith bench --save-bed` writes it.
#
#   run_lammps.sh [STEPS [THREADS]]      (defaults: 20000 1)
#
# Converts the bed to a LAMMPS data file in a temp dir, runs in.bed25k and
# prints key=value lines at the end (stdout); LAMMPS's thermo table goes to
# stderr. THREADS=1 runs LAMMPS serially. THREADS>1 uses the OPENMP package
# (-sf omp -pk omp T) when the binary has it, otherwise MPI ranks
# (mpirun -np T), reported as mode=omp / mode=mpi.
#
# Environment: BED (the bed CSV; required), XHI (bin width, m; default 0.5), LMP (LAMMPS
# binary; default: first of lmp lmp_serial lmp_mpi on PATH), KEEP=1 keeps the temp dir.
set -euo pipefail

STEPS=${1:-20000}
THREADS=${2:-1}
case $STEPS in ''|*[!0-9]*) echo "STEPS must be a positive integer" >&2; exit 2;; esac
case $THREADS in ''|*[!0-9]*) echo "THREADS must be a positive integer" >&2; exit 2;; esac
[ "$STEPS" -ge 1 ] && [ "$THREADS" -ge 1 ] || { echo "STEPS, THREADS >= 1" >&2; exit 2; }

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
[ -n "${BED:-}" ] && [ -f "$BED" ] || { echo "bed CSV not found (set BED=)" >&2; exit 2; }
XHI=${XHI:-0.5}

if [ -z "${LMP:-}" ]; then
  for c in lmp lmp_serial lmp_mpi; do
    if command -v "$c" >/dev/null 2>&1; then LMP=$(command -v "$c"); break; fi
  done
fi
[ -n "${LMP:-}" ] || { echo "no LAMMPS binary (lmp, lmp_serial, lmp_mpi) on PATH; set LMP=" >&2; exit 2; }

TMP=$(mktemp -d "${TMPDIR:-/tmp}/regolith-lammps.XXXXXX")
if [ "${KEEP:-0}" = 1 ]; then echo "temp dir: $TMP" >&2; else trap 'rm -rf "$TMP"' EXIT; fi

python3 "$HERE/bed_to_lammps.py" "$BED" "$TMP/bed.data" --xhi "$XHI" >"$TMP/convert.txt"

# LAMMPS version and packages
"$LMP" -h >"$TMP/help.txt" 2>&1 || true
VERSION=$(sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' "$TMP/help.txt" | head -1)
PKGS=$(sed -n '/^Installed packages:/,/^List of individual/p' "$TMP/help.txt")
for p in GRANULAR; do
  grep -qw "$p" <<<"$PKGS" || { echo "LAMMPS binary $LMP lacks the $p package" >&2; exit 2; }
done

# thermo every few thousand steps (at most 5000), at least 4 lines per run
THERMO=$(( STEPS / 4 )); [ "$THERMO" -gt 5000 ] && THERMO=5000; [ "$THERMO" -lt 1 ] && THERMO=1

ARGS=(-in "$HERE/in.bed25k" -var data "$TMP/bed.data" -var steps "$STEPS" -var xhi "$XHI" -var thermo "$THERMO"
      -log "$TMP/log.lammps" -screen "$TMP/screen.txt" -nocite)
export OMP_NUM_THREADS=1
TIMEV=""
if [ -x /usr/bin/time ] && /usr/bin/time -v true >/dev/null 2>&1; then TIMEV=/usr/bin/time; fi
MODE=serial
NPROC=1
cd "$TMP"
if [ "$THREADS" -gt 1 ] && grep -qw OPENMP <<<"$PKGS"; then
  MODE=omp
  export OMP_NUM_THREADS=$THREADS
  ARGS=(-sf omp -pk omp "$THREADS" "${ARGS[@]}")
elif [ "$THREADS" -gt 1 ]; then
  command -v mpirun >/dev/null 2>&1 || { echo "binary has no OPENMP package and no mpirun: cannot run $THREADS threads" >&2; exit 2; }
  MODE=mpi
  NPROC=$THREADS
fi

set +e
if [ "$MODE" = mpi ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 TMPD="$TMP"
  if [ -n "$TIMEV" ]; then
    # one /usr/bin/time per rank; peak RSS = sum over ranks
    mpirun -np "$THREADS" sh -c '/usr/bin/time -v -o "$TMPD/time.${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}" "$@"' sh "$LMP" "${ARGS[@]}"
  else
    mpirun -np "$THREADS" "$LMP" "${ARGS[@]}"
  fi
  RC=$?
else
  if [ -n "$TIMEV" ]; then
    "$TIMEV" -v -o "$TMP/time.0" "$LMP" "${ARGS[@]}"
  else
    "$LMP" "${ARGS[@]}"
  fi
  RC=$?
fi
set -e
if [ $RC -ne 0 ]; then
  echo "LAMMPS failed (rc=$RC); tail of its output:" >&2
  tail -20 "$TMP/screen.txt" >&2 || true
  exit $RC
fi

# thermo table and loop line, for the record
sed -n '/^ *Step /,/^Loop time/p' "$TMP/log.lammps" >&2

LOOP=$(grep '^Loop time of' "$TMP/log.lammps" | tail -1)
# Loop time of X on P procs for N steps with M atoms
read -r SECONDS_ PROCS NSTEPS NATOMS < <(sed -E 's/^Loop time of ([^ ]+) on ([0-9]+) procs for ([0-9]+) steps with ([0-9]+) atoms.*/\1 \2 \3 \4/' <<<"$LOOP")
[ -n "${NATOMS:-}" ] || { echo "could not parse the Loop time line: $LOOP" >&2; exit 1; }

if [ -n "$TIMEV" ]; then
  RSS_KB=$(cat "$TMP"/time.* | sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): \([0-9]*\)/\1/p' | awk '{s+=$1} END {print s+0}')
  PEAK=$(awk -v k="$RSS_KB" 'BEGIN {printf "%.1f", k/1024}')
  MEMSRC="/usr/bin/time -v maximum resident set size (summed over $NPROC process(es))"
else
  # LAMMPS's own estimate of its allocations (MB per rank, max), times ranks
  M=$(sed -n 's/^Per MPI rank memory allocation (min\/avg\/max) = [^|]*|[^|]*| *\([0-9.eE+-]*\) Mbytes/\1/p' "$TMP/log.lammps" | tail -1)
  PEAK=$(awk -v m="$M" -v n="$NPROC" 'BEGIN {printf "%.1f", m*n}')
  MEMSRC="LAMMPS 'Per MPI rank memory allocation' max x ranks (not RSS: no /usr/bin/time)"
fi
# final thermo row: step atoms ke erot vmax mass cpu
LAST=$(sed -n '/^ *Step /,/^Loop time/p' "$TMP/log.lammps" | grep -E '^ *[0-9]+ ' | tail -1)
read -r _ T_ATOMS T_KE T_EROT T_VMAX _ _ <<<"$LAST"

echo "peer=lammps"
echo "lammps_version=$VERSION"
echo "mode=$MODE"
echo "particles=$NATOMS"
echo "steps=$NSTEPS"
echo "threads=$THREADS"
echo "procs=$PROCS"
echo "seconds=$SECONDS_"
awk -v m="$NATOMS" -v n="$NSTEPS" -v s="$SECONDS_" 'BEGIN {printf "particle_steps_per_s=%.4g\n", m*n/s}'
echo "peak_rss_mb=$PEAK"
echo "peak_rss_source=$MEMSRC"
echo "final_atoms=$T_ATOMS"
echo "final_ke_j=$T_KE"
echo "final_erot_j=$T_EROT"
echo "final_vmax_m_s=$T_VMAX"
