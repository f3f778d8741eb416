#!/usr/bin/env bash
# Runs what is left of the calibration studies in place, one study after another, shortest
# first: biaxial (~1.6 h; its earlier records were made on a machine since handed back), the
# biaxial choices (~3.6 h), then the rest of repose (1/6 g, 21 runs of ~1 h each) and
# repose-lunar (the repose choices are done), then the lever-arm studies (biaxial-lever, whose
# radius half are biaxial-choices' runs, and repose-lever, whose radius half are repose's: --reuse
# copies them in). Each `regolith run` resumes where its study
# stopped and does nothing for a finished one, so the queue can be started again at any time.
# Runs nice, two jobs of one thread (the machine's 2 cores). Records are committed apart
# (watch_records.sh, or stage_records.sh by hand).
# Usage: docs/calibration/run_queue.sh [REGOLITH]   (default build/bin/regolith)
set -uo pipefail
cd "$(dirname "$0")/../.."
regolith=$(realpath "${1:-build/bin/regolith}")
export OMP_WAIT_POLICY=PASSIVE
step() {
  echo "$(date -u +%FT%TZ) queue: $*"
  nice -n 5 "$regolith" run "$@" --out docs/calibration/studies --jobs 2 --threads 1
  local rc=$?
  # 130: interrupted (Ctrl-C, SIGTERM): stop the queue; anything else: go on to the next study.
  [ "$rc" = 130 ] && { echo "queue: interrupted"; exit 130; }
  [ "$rc" = 0 ] || echo "queue: $1 ended with exit $rc (see its status); going on"
}
step manifests/biaxial.toml
step manifests/biaxial_choices.toml
# The runs that answer "does the angle depend on gravity?" at the paper's xi = 0.4 first (1/6 g,
# both environments), then the rest of the damping sweep at 1/6 g: a machine handed back between
# sessions keeps no checkpoints, so what a session can finish is what it should run.
step manifests/repose.toml --only gravity=0.1667,repose.damping_ratio=0.4
step manifests/repose_lunar.toml --only gravity=0.1667
step manifests/repose.toml
step manifests/repose_lunar.toml
step manifests/repose_choices.toml
step manifests/biaxial_lever.toml --reuse docs/calibration/studies/biaxial-choices
step manifests/repose_lever.toml --reuse docs/calibration/studies/repose
echo "$(date -u +%FT%TZ) queue: all studies done"
