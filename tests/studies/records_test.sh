#!/usr/bin/env bash
# The calibration records committed in data/records stand behind the README's
# tables: each study's summary.csv, and every other table committed beside it (mohr_coulomb.csv),
# must be what `regolith summarize` makes of its run records today (bit for bit), so every
# row's run must have finished, and `status` must read the study.
# A change to the result files' schema that old records can no longer be read by fails here.
set -euo pipefail
regolith=$1
records=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/regolith-records.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }

studies=0
for dir in "$records"/*/; do
  name=$(basename "$dir")
  [ "$name" = cache ] && continue
  [ -f "$dir/manifest.toml" ] || continue
  echo "-- $name"
  copy="$work/$name"
  # The records only: no checkpoints, final states or stage cache (as a fresh clone has them).
  cp -r "$dir" "$copy"
  find "$copy" \( -name '*.h5' -o -name progress.json -o -name .lock \) -delete
  [ -f "$copy/summary.csv" ] || fail "$name has no summary.csv"
  # Every committed table (summary.csv, mohr_coulomb.csv, ...) is remade from the records.
  mkdir -p "$work/$name.committed"
  mv "$copy"/*.csv "$work/$name.committed/"
  "$regolith" summarize "$copy" > "$work/$name.log" 2>&1 || { cat "$work/$name.log"; fail "summarize $name"; }
  for table in "$work/$name.committed"/*.csv; do
    t=$(basename "$table")
    [ -f "$copy/$t" ] || fail "$name/$t is committed but its records make no such table"
    cmp "$table" "$copy/$t" || { diff "$table" "$copy/$t" | head -20; fail "$name/$t is not what its records give"; }
  done
  # summarize lists finished runs only (run.json done, result.json there), so a committed row
  # whose run is not finished has already failed the comparison.
  rows=$(($(wc -l < "$copy/summary.csv") - 1))
  [ "$rows" -gt 0 ] || fail "$name has no finished runs"
  "$regolith" status "$copy" > "$work/$name.status" 2>&1 || { cat "$work/$name.status"; fail "status $name"; }
  grep -q "finished runs by binary" "$work/$name.status" || { cat "$work/$name.status"; fail "status $name names no binary"; }
  echo "   $rows runs: its tables match its records"
  studies=$((studies + 1))
done
[ "$studies" -gt 0 ] || fail "no studies in $records"
echo "PASSED: $studies studies"
