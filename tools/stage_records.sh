#!/usr/bin/env bash
# Stages the calibration studies' records for a commit: each study's manifest and tables and its
# finished runs only (run.json "done" and result.json there; runs still going stay out).
# `regolith run` rewrites the tracked summary.csv and manifest.toml copies, so never
# `git commit -a` here: run this, look at `git status`, then commit.
# Usage: tools/stage_records.sh [REGOLITH]   (default build/bin/regolith)
set -euo pipefail
cd "$(dirname "$0")/.."
regolith=${1:-build/bin/regolith}
records=data/records
git reset -q -- "$records"
for dir in "$records"/*/; do
  [ "$(basename "$dir")" = cache ] && continue
  [ -f "$dir/manifest.toml" ] || continue
  "$regolith" summarize "$dir" > /dev/null
  git add -- "$dir/manifest.toml" "$dir"*.csv
  for run in "$dir"*/; do
    [ -f "$run/result.json" ] && grep -q '^  "status": "done"' "$run/run.json" 2>/dev/null && git add -- "$run"
  done
done
git status --short -- "$records" | grep -v '^??' || true
