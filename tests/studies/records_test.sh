#!/usr/bin/env bash
# The calibration records committed in docs/calibration/studies stand behind the README's
# tables: each study's summary.csv must be what `regolith summarize` makes of its run records
# today (bit for bit), every row's run must have finished, and `status` must read the study.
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
  mkdir -p "$copy"
  (cd "$dir" && find . -name '*.h5' -prune -o -name progress.json -prune -o -name .lock -prune -o -type f -print |
     while read -r f; do mkdir -p "$copy/$(dirname "$f")"; cp "$f" "$copy/$f"; done)
  [ -f "$copy/summary.csv" ] || fail "$name has no summary.csv"
  mv "$copy/summary.csv" "$work/$name.committed.csv"
  "$regolith" summarize "$copy" > "$work/$name.log" 2>&1 || { cat "$work/$name.log"; fail "summarize $name"; }
  cmp "$work/$name.committed.csv" "$copy/summary.csv" || {
    diff "$work/$name.committed.csv" "$copy/summary.csv" | head -20
    fail "$name/summary.csv is not what its records give"
  }
  rows=$(($(wc -l < "$copy/summary.csv") - 1))
  [ "$rows" -gt 0 ] || fail "$name has no finished runs"
  tail -n +2 "$copy/summary.csv" | cut -d, -f1 | while read -r id; do
    grep -q '"status": "done"' "$copy/$id/run.json" || fail "$name/$id is in the summary but not done"
    [ -f "$copy/$id/result.json" ] || fail "$name/$id has no result.json"
  done
  "$regolith" status "$copy" > "$work/$name.status" 2>&1 || { cat "$work/$name.status"; fail "status $name"; }
  grep -q "finished runs by binary" "$work/$name.status" || { cat "$work/$name.status"; fail "status $name names no binary"; }
  echo "   $rows runs: summary.csv matches its records"
  studies=$((studies + 1))
done
[ "$studies" -gt 0 ] || fail "no studies in $records"
echo "PASSED: $studies studies"
