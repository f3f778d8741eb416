#!/usr/bin/env bash
# Cost per particle-step against the bed's size: generated beds of 1e4, 1e5 and 1e6 disks (the
# same deposited ground laid side by side, bench_bed.hpp), about 2e8 particle-steps each, at 1
# and 2 threads, terrestrial, in one invocation. Prints one line per run, then per size: the
# cost relative to the smallest bed, the 2-thread speed-up and the memory per disk. Usage:
#   tests/bench/scale.sh [SIZES...]        (default: 10000 100000 1000000)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
regolith=$root/build/bin/regolith
[ -x "$regolith" ] || { echo "scale.sh: build first (make)" >&2; exit 2; }
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(10000 100000 1000000)
echo "host=$(hostname) cpus=$(nproc) date=$(date -u +%FT%TZ)"
declare -A rate rss parts
for n in "${sizes[@]}"; do
  steps=$((200000000 / n)); [ "$steps" -ge 200 ] || steps=200
  for t in 1 2; do
    out=$("$regolith" bench --generate "$n" --bed-cache "$root/runs/bench-beds" --steps "$steps" --threads "$t" 2>/dev/null)
    rate[$n.$t]=$(sed -n 's/^particle_steps_per_s=//p' <<<"$out")
    rss[$n.$t]=$(sed -n 's/^peak_rss_mb=//p' <<<"$out")
    parts[$n]=$(sed -n 's/^particles=//p' <<<"$out")
    echo "n=$n particles=${parts[$n]} threads=$t steps=$steps particle_steps_per_s=${rate[$n.$t]} peak_rss_mb=${rss[$n.$t]}"
  done
done
first=${sizes[0]}
python3 - "$first" "${sizes[@]}" <<PY
import sys
rate = {$(for k in "${!rate[@]}"; do printf '"%s": %s, ' "$k" "${rate[$k]}"; done)}
rss = {$(for k in "${!rss[@]}"; do printf '"%s": %s, ' "$k" "${rss[$k]}"; done)}
parts = {$(for k in "${!parts[@]}"; do printf '"%s": %s, ' "$k" "${parts[$k]}"; done)}
first, sizes = sys.argv[1], sys.argv[2:]
print("| disks | cost per particle-step, 1 thread (vs %s) | 2 threads / 1 thread | peak RSS, MB | RSS per disk, kB |" % first)
print("|---|---|---|---|---|")
for n in sizes:
    cost = rate[first + ".1"] / rate[n + ".1"]
    print(f"| {parts[n]} | {cost:.2f} | {rate[n + '.2'] / rate[n + '.1']:.2f} | {rss[n + '.1']:.0f} | {rss[n + '.1'] * 1024 / parts[n]:.2f} |")
big, small = sizes[-1], sizes[0]
if parts[big] > parts[small]:
    marginal = (rss[big + ".1"] - rss[small + ".1"]) * 1024 / (parts[big] - parts[small])
    print(f"marginal memory per disk ({small} -> {big}): {marginal:.2f} kB")
PY
