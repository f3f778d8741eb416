#!/usr/bin/env bash
# CI's gate on the physics: the smoke cutting study's tables must match the reference in
# manifests/reference/smoke/ within tight tolerances (the engine is deterministic). Changing
# the physics on purpose means regenerating the reference (`make smoke-reference`) in the same
# commit, saying in the message why the numbers moved.
# Also: another thread count gives bit-identical tables, every run wrote its outputs, and a
# run re-made from its ground needs no specimen.
set -euo pipefail
regolith=$1
manifest=$2
reference=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/regolith-smoke.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }

echo "-- smoke study (2 jobs x 1 thread)"
"$regolith" run "$manifest" --out "$work/a" --jobs 2 --threads 1 > "$work/a.log" 2>&1 || { cat "$work/a.log"; fail "smoke run"; }
study="$work/a/smoke"
for f in run.json result.json series.csv series.h5 heap.csv final.h5 snapshots/particles.pvd snapshots/maps.pvd; do
  [ "$(ls "$study"/*/$f | wc -l)" = 6 ] || fail "every run has $f"
done
[ "$(ls "$work/a/cache"/consolidated-* -d | wc -l)" = 6 ] || fail "one consolidated ground per gravity x environment"
[ "$(ls "$work/a/cache"/specimen-* -d | wc -l)" = 1 ] || fail "one specimen for the seed"

echo "-- tables against the reference"
status=0
for t in summary.csv vdw_fraction.csv fits.csv; do
  echo "== $t"
  "$regolith" diff "$reference/$t" "$study/$t" --rtol 1e-9 --atol 1e-12 || status=1
done
[ $status = 0 ] || fail "tables differ from $reference (regenerate with 'make smoke-reference' if on purpose)"

echo "-- one thread count more: bit-identical"
"$regolith" run "$manifest" --out "$work/b" --jobs 1 --threads 2 --only gravity=5 > "$work/b.log" 2>&1 || { cat "$work/b.log"; fail "2-thread run"; }
for id in $(ls "$work/b/smoke" | grep -v '\.'); do
  [ -d "$work/b/smoke/$id" ] || continue
  cmp "$study/$id/series.csv" "$work/b/smoke/$id/series.csv" || fail "run $id: series differ between 1 and 2 threads"
done
echo "-- a run whose ground is made needs no specimen: none is made again"
cp -a "$work/a" "$work/c"
rm -rf "$work/c/cache"/specimen-*
redo=$(ls -d "$work/c/smoke"/*/ | head -n 1)
rm -rf "$redo"
"$regolith" run "$manifest" --out "$work/c" --jobs 1 --threads 2 > "$work/c.log" 2>&1 || { cat "$work/c.log"; fail "re-run of one run"; }
grep -q "0 specimen(s), 1 consolidated ground(s); 1 job(s) to do" "$work/c.log" || { cat "$work/c.log"; fail "only the run is to do"; }
[ -z "$(ls -d "$work/c/cache"/specimen-* 2>/dev/null)" ] || fail "the specimen was made again"
cmp "$study/$(basename "$redo")/series.csv" "$redo/series.csv" || fail "the re-made run differs"
echo "smoke study OK"
