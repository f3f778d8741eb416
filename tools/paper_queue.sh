#!/usr/bin/env bash
# Runs the paper-size reproduction (issue: the paper at its own scale) outside the checkout, one
# step after another, each a resumable `regolith run` that does nothing for finished runs. The
# binary is copied first, so the checkout can be rebuilt while the queue runs (engine changes
# keep the bits; the copied binary stays the one that started). The order puts the runs that
# say most soonest: one whole cut (1/6 g, terrestrial, seed 1: the shared specimen, its
# consolidated ground and the cut), its lunar twin, the blade sensitivities at paper size (short
# cuts on the 1/6 g and 5 g grounds, which make the 5 g ones), the ground's initial state at the
# other gravities, then 5 g, the resolution ladder's coarse seeds, the biaxial test at the
# cut's stresses, the rest of seed 1, the ladder's middle rung, seeds 2-3 at 1/6 g and 5 g, the
# repose calibration on the ramped grounds, and the rest of the sweep. Runs nice, one job at a
# time on all the cores by default. Copy finished records into the repository with tools/copy_records.sh
# DIR/paper (and DIR/consolidation, DIR/ladder-coarse, ...). Runs already recorded in
# data/records (a queue begun on another machine) are copied in (`--reuse`), not run again.
# Usage: tools/paper_queue.sh [DIR [REGOLITH]]   (default ../runs, build/bin/regolith)
#   env JOBS (default 1): runs at a time, the cores shared by the runner among the jobs that can
#   run. One cut on both cores (4.6-7e7 particle-steps/s: 2.2e11 in about an hour) is done in
#   two thirds of the time two side by side take (3.5-4e7 each): what a session that may not
#   get this machine back can still finish. JOBS=2 suits a machine busy with builds and tests,
#   which slow one one-thread job instead of every barrier of a two-thread one.
#   env THREADS (default: unset, the runner shares the cores): threads per job, fixed; a run
#   stopped and started again with other threads keeps its bits.
#   env CHECKPOINT (default 300): wall seconds between checkpoints (the manifests' 900 s is in
#   their run ids; a session that ends with a kill loses at most this much of each job).
#   env ALLOW_DIRTY=1: accept a binary built from an uncommitted tree (refused otherwise: its runs'
#   provenance would name a commit that is not the code that made them).
set -uo pipefail
cd "$(dirname "$0")/.."
dir=$(realpath -m "${1:-../runs}")
mkdir -p "$dir/bin" "$dir/manifests"
bin="${2:-build/bin/regolith}"
version=$("$bin" --version) || { echo "paper queue: $bin does not run" >&2; exit 2; }
if [[ "$version" == *dirty* && "${ALLOW_DIRTY:-0}" != 1 ]]; then
  echo "paper queue: $bin is built from an uncommitted tree ($version);" \
    "commit and rebuild, or set ALLOW_DIRTY=1" >&2
  exit 2
fi
cp "$bin" "$dir/bin/regolith"
cp manifests/paper.toml manifests/consolidation.toml manifests/paper_blade_friction.toml \
  manifests/paper_blade_vdw.toml manifests/ladder_coarse.toml manifests/ladder_mid.toml \
  manifests/repose_ramped.toml manifests/biaxial_low.toml "$dir/manifests/"
rm -rf "$dir/records" && cp -r data/records "$dir/records"
reuse=()
for r in "$dir"/records/*/; do reuse+=(--reuse "$r"); done
# No wait policy of our own: the runner's (a short spin where the jobs fit the free cores, a
# sleep where they do not). A lone two-thread cut made to sleep stepped 4.0e7 particle-steps/s
# against 4.6-7.1e7 spinning (the 2 g cut, 2026-12-25; tests/bench/RESULTS.md).
log="$dir/paper.log"
threads=()
[ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
step() {
  echo "$(date -u +%FT%TZ) paper queue: $*" | tee -a "$log"
  nice -n 10 "$dir/bin/regolith" run "$@" --out "$dir" --jobs "${JOBS:-1}" "${threads[@]}" \
    --checkpoint-interval "${CHECKPOINT:-300}" "${reuse[@]}" >> "$log" 2>&1
  local rc=$?
  [ "$rc" = 130 ] && { echo "paper queue: interrupted" | tee -a "$log"; exit 130; }
  [ "$rc" = 0 ] || echo "paper queue: $1 ended with exit $rc; going on" | tee -a "$log"
}
m="$dir/manifests"
step "$m/paper.toml" --only seed=1,gravity=0.1667,environment=terrestrial
step "$m/paper.toml" --only seed=1,gravity=0.1667
# The blade's contact at paper size (§5 of the issue; 0.05 m/s, under an hour each), on the
# 1/6 g and 5 g grounds.
step "$m/paper_blade_friction.toml"
step "$m/paper_blade_vdw.toml"
# The ground's initial state at every gravity (minutes each once the specimen is made), then 5 g.
step "$m/consolidation.toml"
step "$m/paper.toml" --only seed=1,gravity=5
# The resolution ladder's spread (§3 of the issue): three seeds on the coarse disks (minutes),
# then the middle rung (about an hour on two cores).
step "$m/ladder_coarse.toml"
# The biaxial test at the cut's own stresses, 2.5 and 5 kPa (an hour of both cores).
step "$m/biaxial_low.toml"
step "$m/paper.toml" --only seed=1
step "$m/ladder_mid.toml"
step "$m/paper.toml" --only gravity=0.1667
step "$m/paper.toml" --only gravity=5
# The calibration's slumps again on grounds of today's consolidation (§1: calibration and
# reproduction on the same soil; about 4.5 h of one core), then the rest of the sweep.
step "$m/repose_ramped.toml"
step "$m/paper.toml"
echo "$(date -u +%FT%TZ) paper queue: all done" | tee -a "$log"
