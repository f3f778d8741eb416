#!/usr/bin/env bash
# Functional check of `regolith bench` (not a timing), on a bed the project makes itself
# (--generate): the key=value interface is complete, and the state hash is the same at 1 and 2
# threads and with the SIMD and the scalar disk–disk kernel, in both environments; the bed saved
# with --save-bed and read back with its width gives the same run. That the arithmetic itself is
# unchanged is the engine fingerprint's test (EngineFingerprint.IsTheOneEveryCommittedRecordWasMadeWith).
set -euo pipefail
regolith=$1
cache=$(mktemp -d "${TMPDIR:-/tmp}/regolith-bench-smoke.XXXXXX")
trap 'rm -rf "$cache"' EXIT
for env in terrestrial lunar; do
  declare -A hash=()
  for t in 1 2; do
    for kernel in simd scalar; do
      out=$("$regolith" bench --generate 1500 --bed-cache "$cache" --steps 300 --threads $t --kernel $kernel \
            --environment $env --save-bed "$cache/bed.csv" 2>/dev/null)
      for key in bed width particles steps threads kernel simd_target seconds particle_steps_per_s peak_rss_mb \
                 peak_rss_kb_per_disk state_hash; do
        grep -q "^$key=" <<<"$out" || { echo "missing $key= in bench output"; exit 1; }
      done
      grep -qx "particles=1500" <<<"$out" || { echo "wrong particle count"; exit 1; }
      hash[$t$kernel]=$(sed -n 's/^state_hash=//p' <<<"$out")
      width=$(sed -n 's/^width=//p' <<<"$out")
    done
  done
  for v in "${hash[@]}"; do
    [ "$v" = "${hash[1simd]}" ] || { echo "$env: state_hash differs between threads or kernels: ${hash[*]}"; exit 1; }
  done
  again=$("$regolith" bench --bed "$cache/bed.csv" --width "$width" --steps 300 --environment $env 2>/dev/null |
          sed -n 's/^state_hash=//p')
  [ "$again" = "${hash[1simd]}" ] || { echo "$env: the saved bed gives $again, not ${hash[1simd]}"; exit 1; }
  echo "$env: state_hash ${hash[1simd]} at 1 and 2 threads, SIMD and scalar, and from the saved bed"
done
