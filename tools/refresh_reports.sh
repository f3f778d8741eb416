#!/usr/bin/env bash
# Writes each calibration study's `regolith report` from its committed records alone into
# docs/calibration/reports/<study>/ (report.md and its figures), for the README to link to.
# `regolith report` writes into the folder it reads, so it reads a copy: the finished runs'
# records, without the final states (*.h5), checkpoints, progress files or unfinished runs.
# Usage: tools/refresh_reports.sh [REGOLITH [STUDY...]]   (default build/bin/regolith,
# every study)
set -euo pipefail
cd "$(dirname "$0")/.."
regolith=$(realpath "${1:-build/bin/regolith}")
shift || true
only=" $* "
records=data/records
out=docs/calibration/reports
tmp=$(mktemp -d "${TMPDIR:-/tmp}/regolith-reports.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
for dir in "$records"/*/; do
  name=$(basename "$dir")
  [ "$name" = cache ] || [ ! -f "$dir/summary.csv" ] && continue
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || continue
  cp -r "$dir" "$tmp/$name"
  find "$tmp/$name" \( -name '*.h5' -o -name progress.json -o -name .lock -o -name 'report.*' \) -delete
  for run in "$tmp/$name"/*/; do [ -f "$run/result.json" ] || rm -rf "$run"; done
  rm -rf "$tmp/$name/figures"
  "$regolith" report "$tmp/$name"
  # The report names the folder it read: name the records' folder, not the copy.
  sed -i "s|$tmp/$name|$records/$name|g" "$tmp/$name/report.md"
  # Replace the old report whole, only once the new one is complete.
  mkdir -p "$out/$name.new"
  cp "$tmp/$name/report.md" "$out/$name.new/"
  [ -d "$tmp/$name/figures" ] && cp -r "$tmp/$name/figures" "$out/$name.new/"
  rm -rf "$out/$name"
  mv "$out/$name.new" "$out/$name"
  echo "$out/$name/report.md: $(grep -c '' "$out/$name/report.md") lines, $(ls "$out/$name/figures" 2>/dev/null | wc -l) figure(s)"
done
