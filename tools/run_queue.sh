#!/usr/bin/env bash
# Runs what is left of the calibration studies in place, one study after another: biaxial and
# the biaxial choices, then repose at 1/6 g (the paper's xi = 0.4 first, both environments, then
# the damping sweep's ends), the rest of repose and repose-lunar, the repose choices, and the
# lever-arm studies (biaxial-lever, whose radius half are biaxial-choices' runs, and
# repose-lever, whose radius half are repose's: --reuse copies them in), and repose-clamp and
# repose-dashpots (ahead of repose's last 1/6 g slumps; their default half are repose's). Each `regolith run`
# resumes where its study stopped and does nothing for a finished one, so the queue can be
# started again at any time.
#
# Two lanes (the machine's 2 cores) go down the same list, each a `regolith run --jobs 1`: a run
# the other lane holds is left to it (its lock; a stage it holds is waited for), and a lane that
# finds nothing left to take in a study goes on to the next. So neither core idles while the
# other finishes a study's last slump, as one `--jobs 2` runner per study did. Runs nice. Records are committed apart
# (watch_records.sh, or stage_records.sh by hand).
# Usage: tools/run_queue.sh [REGOLITH [LANES]]   (default build/bin/regolith, 2 lanes)
set -uo pipefail
cd "$(dirname "$0")/.."
regolith=$(realpath "${1:-build/bin/regolith}")
lanes=${2:-2}
export OMP_WAIT_POLICY=PASSIVE
step() {
  echo "$(date -u +%FT%TZ) queue lane $lane: $*"
  nice -n 5 "$regolith" run "$@" --out data/records --jobs 1 --threads 1
  local rc=$?
  # 130: interrupted (Ctrl-C, SIGTERM): stop this lane; 4: what is left of the study is the
  # other lane's (runs it holds); anything else (a failed job): go on to the next study.
  [ "$rc" = 130 ] && { echo "queue lane $lane: interrupted"; exit 130; }
  [ "$rc" = 4 ] && { echo "queue lane $lane: $1: the rest is the other lane's; going on"; return; }
  [ "$rc" = 0 ] || echo "queue lane $lane: $1 ended with exit $rc (see its status); going on"
}
queue() {
  step manifests/biaxial.toml
  step manifests/biaxial_choices.toml
  step manifests/repose.toml --only gravity=0.1667,repose.damping_ratio=0.4
  step manifests/repose_lunar.toml --only gravity=0.1667
  # Then 1/6 g's damping sweep ends first (xi 0.7, then 0.1, on every seed): a machine handed
  # back mid-sweep leaves a slope on each seed rather than one seed's whole sweep.
  step manifests/repose.toml --only gravity=0.1667,repose.damping_ratio=0.7
  step manifests/repose.toml --only gravity=0.1667,repose.damping_ratio=0.1
  # The dashpot's clamp against the rise with damping (5 g: about an hour of the 2 cores), the
  # sweep's ends first; its clamped half is repose's, copied in.
  step manifests/repose_clamp.toml --reuse data/records/repose --only repose.damping_ratio=0.1
  step manifests/repose_clamp.toml --reuse data/records/repose --only repose.damping_ratio=0.7
  step manifests/repose_clamp.toml --reuse data/records/repose
  # Which dashpots the slump's ratio sets (5 g, about an hour of the 2 cores), the ends first;
  # its normal-only half is repose's, copied in.
  step manifests/repose_dashpots.toml --reuse data/records/repose --only repose.damping_ratio=0.1
  step manifests/repose_dashpots.toml --reuse data/records/repose --only repose.damping_ratio=0.7
  step manifests/repose_dashpots.toml --reuse data/records/repose
  step manifests/repose.toml
  step manifests/repose_lunar.toml
  step manifests/repose_choices.toml
  step manifests/biaxial_lever.toml --reuse data/records/biaxial-choices
  step manifests/repose_lever.toml --reuse data/records/repose
  echo "$(date -u +%FT%TZ) queue lane $lane: all studies done"
}
pids=()
for ((l = 1; l <= lanes; ++l)); do
  lane=$l queue &
  pids+=($!)
  sleep 20  # the first lane takes the first job before the next looks
done
# A signal to the queue stops each lane's runner (which checkpoints its jobs) and the lane.
trap 'for p in "${pids[@]}"; do pkill -TERM -P "$p"; kill -TERM "$p"; done 2>/dev/null' INT TERM
wait
