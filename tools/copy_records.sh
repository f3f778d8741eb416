#!/usr/bin/env bash
# Copies a study's records into the repository (data/records/<study>/): its manifest and tables,
# and of each finished run (run.json "done" and result.json there) its run.json, result.json and
# CSV series; never checkpoints, HDF5, VTK snapshots, logs or locks. The tables are then remade
# from the copied runs alone, so they show exactly the runs that travel (the records test holds
# them to that).
# Usage: tools/copy_records.sh STUDY_DIR [REGOLITH]   (default build/bin/regolith)
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:?usage: tools/copy_records.sh STUDY_DIR [REGOLITH]}
regolith=${2:-build/bin/regolith}
dest=data/records/$(basename "$src")
mkdir -p "$dest"
cp "$src/manifest.toml" "$dest/"
for run in "$src"/*/; do
  id=$(basename "$run")
  [ -f "$run/result.json" ] && grep -q '"status": "done"' "$run/run.json" 2>/dev/null || continue
  # A run copied in from these records (run --reuse) is already here, as it was made.
  [ -f "$dest/$id/run.json" ] && grep -q '"reused_from"' "$run/run.json" && continue
  mkdir -p "$dest/$id"
  cp "$run/run.json" "$run/result.json" "$dest/$id/"
  for f in "$run"/*.csv; do [ -f "$f" ] && cp "$f" "$dest/$id/"; done
done
"$regolith" summarize "$dest" > /dev/null
echo "$dest: $(($(wc -l < "$dest/summary.csv") - 1)) finished runs"
