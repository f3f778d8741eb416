#!/usr/bin/env bash
# Functional check of `regolith bench` (not a timing): the key=value interface is complete and
# the state hash is the same at 1 and 2 threads, for both environments, and is the state hash of
# binary 5fb37ed, which made the calibration records (docs/calibration/studies): a change to the
# stepping's arithmetic, however small, fails here. Change the expected hashes only with the physics,
# and say so where those records are described (README).
set -euo pipefail
regolith=$1
bed=$2
[ -f "$bed" ] || { echo "bench bed $bed not found: skipped"; exit 0; }
declare -A expected=([terrestrial]=011816ca7a20ebe9 [lunar]=d2fae6053912e439)
for env in terrestrial lunar; do
  declare -A hash=()
  for t in 1 2; do
    out=$("$regolith" bench --bed "$bed" --steps 300 --threads $t --environment $env 2>/dev/null)
    for key in particles steps threads seconds particle_steps_per_s peak_rss_mb state_hash; do
      grep -q "^$key=" <<<"$out" || { echo "missing $key= in bench output"; exit 1; }
    done
    grep -qx "particles=25272" <<<"$out" || { echo "wrong particle count"; exit 1; }
    hash[$t]=$(sed -n 's/^state_hash=//p' <<<"$out")
  done
  [ "${hash[1]}" = "${hash[2]}" ] || { echo "$env: state_hash differs: ${hash[1]} vs ${hash[2]}"; exit 1; }
  [ "${hash[1]}" = "${expected[$env]}" ] || { echo "$env: state_hash ${hash[1]}, not ${expected[$env]} (5fb37ed's)"; exit 1; }
  echo "$env: state_hash ${hash[1]} at 1 and 2 threads"
done
