#!/usr/bin/env bash
# tools/paper_queue.sh with stand-in binaries: one built from an uncommitted tree is refused
# before anything is copied or run; a clean one is copied and called for every step in the
# queue's order, each with the checkpoint override and every record folder to reuse, and no
# wait policy of the queue's own.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "paper_queue_test: $*" >&2; exit 1; }

stand_in() {  # $1 path, $2 version suffix
  cat > "$1" <<SH
#!/bin/sh
[ "\$1" = --version ] && { echo "regolith 0.1.0 (0123abc$2) GNU 12"; exit 0; }
echo "\$* wait=\${OMP_WAIT_POLICY-unset}" >> "$tmp/calls"
SH
  chmod +x "$1"
}

stand_in "$tmp/dirty" ", dirty"
if "$src/tools/paper_queue.sh" "$tmp/q1" "$tmp/dirty" 2> "$tmp/err"; then
  fail "a dirty binary was accepted"
fi
grep -q "uncommitted tree" "$tmp/err" || fail "no reason given: $(cat "$tmp/err")"
[ ! -e "$tmp/q1/bin/regolith" ] || fail "a dirty binary was copied"
[ ! -e "$tmp/calls" ] || fail "a dirty binary was run"

stand_in "$tmp/clean" ""
ALLOW_DIRTY=1 "$src/tools/paper_queue.sh" "$tmp/q0" "$tmp/dirty" > /dev/null \
  || fail "ALLOW_DIRTY=1 did not let the dirty binary through"
rm -f "$tmp/calls"
"$src/tools/paper_queue.sh" "$tmp/q2" "$tmp/clean" > /dev/null || fail "a clean binary was refused"
cmp -s "$tmp/clean" "$tmp/q2/bin/regolith" || fail "the binary was not copied"
grep -q "all done" "$tmp/q2/paper.log" || fail "the queue did not finish"
first=$(head -n 1 "$tmp/calls")
[[ "$first" == "run $tmp/q2/manifests/paper.toml --only seed=1,gravity=0.1667,environment=terrestrial "* ]] \
  || fail "first step is not the 1/6 g terrestrial cut: $first"
records=$(find "$src/data/records" -mindepth 1 -maxdepth 1 -type d | wc -l)
while read -r call; do
  [[ "$call" == *"--checkpoint-interval 300"* ]] || fail "no checkpoint override: $call"
  # The runner alone decides whether threads sleep at barriers (a lone 2-thread cut must spin).
  [[ "$call" == *" wait=unset" ]] || fail "the queue set OMP_WAIT_POLICY itself: $call"
  # By default one job on the cores the runner gives it: no --threads.
  [[ "$call" == *"--jobs 1 "* && "$call" != *"--threads"* ]] || fail "not one job on the runner's cores: $call"
  n=$(grep -o -- "--reuse " <<< "$call" | wc -l)
  [ "$n" = "$records" ] || fail "$n of $records record folders reused: $call"
done < "$tmp/calls"
[ "$(wc -l < "$tmp/calls")" = "$(grep -c '^step ' "$src/tools/paper_queue.sh")" ] \
  || fail "not every step ran"
rm -f "$tmp/calls"
JOBS=2 THREADS=1 "$src/tools/paper_queue.sh" "$tmp/q3" "$tmp/clean" > /dev/null || fail "JOBS=2 THREADS=1 refused"
while read -r call; do
  [[ "$call" == *"--jobs 2 --threads 1 "* ]] || fail "JOBS and THREADS not passed: $call"
done < "$tmp/calls"
echo "paper_queue_test: ok ($(wc -l < "$tmp/calls") steps)"
