#!/usr/bin/env bash
# `regolith render` with no display at all: it starts its own Xvfb, writes the PNG, and leaves
# no X server behind.
set -euo pipefail
regolith=$1
make_fixture=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/regolith-render.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
study=$("$make_fixture" "$work/out" 1)
snapshot=$(ls "$study"/*/snapshots/particles_000.vtp | head -1)
env -u DISPLAY REGOLITH_XVFB=1 "$regolith" render "$snapshot" --field velocity --size 500x250 \
  --out "$work/v.png" 2> "$work/log" || { cat "$work/log"; fail "render"; }
cat "$work/log"
[ -s "$work/v.png" ] || fail "no PNG"
[ "$(head -c 8 "$work/v.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "not a PNG"
# IHDR: width and height as big-endian 32-bit numbers at bytes 16..23.
[ "$(od -An -tu1 -j16 -N8 "$work/v.png" | tr -s ' ' | sed 's/^ //')" = "0 0 1 244 0 0 0 250" ] || fail "size is not 500x250"
pid=$(sed -n 's/.*started Xvfb :[0-9]* (pid \([0-9]*\)).*/\1/p' "$work/log")
[ -n "$pid" ] || fail "did not say it started Xvfb"
sleep 0.2
[ ! -e "/proc/$pid" ] || ! grep -q Xvfb "/proc/$pid/cmdline" 2>/dev/null || fail "Xvfb (pid $pid) left running"
# A real snapshot of the smoke study (lunar, 1 g, 16.5 mm; tests/analysis/data/smoke_run): every
# field renders at the asked size.
real=$3
for field in displacement velocity void_ratio coordination; do
  "$regolith" render "$real" --field "$field" --size 640x320 --contour 0.21 --out "$work/$field.png" \
    2> "$work/log" || { cat "$work/log"; fail "render $field of the smoke snapshot"; }
  [ "$(od -An -tu1 -j16 -N8 "$work/$field.png" | tr -s ' ' | sed 's/^ //')" = "0 0 2 128 0 0 1 64" ] \
    || fail "$field: size is not 640x320"
  [ "$(stat -c %s "$work/$field.png")" -gt 10000 ] || fail "$field: PNG too small to hold a map"
done
"$regolith" render "$work/none.vtp" --out "$work/x.png" 2>/dev/null && fail "a missing snapshot must fail"
"$regolith" render "$real" --field stress --out "$work/x.png" 2>/dev/null && fail "an unknown field must fail"
echo "render CLI OK"
