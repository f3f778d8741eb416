#!/usr/bin/env bash
# End-to-end checks of the study runner on a minute-scale consolidation study:
#  - a finished study does no work when run again; one specimen per seed is shared;
#  - --reuse copies another study's finished runs in, and only unfinished runs' stages are made;
#  - the tables are bit-identical for another thread count, and after two runners at once;
#  - after kill -9 at a random moment, and after Ctrl-C (SIGINT), a re-run finishes only what
#    is missing and gives bit-identical tables;
#  - --checkpoint-interval overrides the manifest's without touching run ids or tables;
#  - a study copied with its records alone (no HDF5, no stage cache) resumes to the same tables;
#    status and run name the binaries that made its runs;
#  - run.json lists every attempt at a run (binary, times, outcome), a cut-off one included;
#  - bad manifests fail before anything runs, naming file:line: key;
#  - a run that goes unstable is reported failed with its cause.
set -euo pipefail
regolith=$1
manifest=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/regolith-runner.XXXXXX")
trap 'rm -rf "$work"' EXIT
study=small-consolidation
fail() { echo "FAILED: $*"; exit 1; }
# The tables, less summary.csv's last two columns (wall_time_s, particle_steps_per_s: timings).
tables() {
  echo "== summary.csv"
  awk -F, -v OFS=, '{NF -= 2; print}' "$1/$study/summary.csv"
  echo "== initial_stress.csv"
  cat "$1/$study/initial_stress.csv"
}

echo "-- reference run (2 jobs x 1 thread)"
"$regolith" run "$manifest" --out "$work/a" --jobs 2 --threads 1 > "$work/a.log" 2>&1 || { cat "$work/a.log"; fail "reference run"; }
[ "$(ls -d "$work/a/cache"/specimen-* | wc -l)" = 2 ] || fail "expected one specimen per seed (2)"
[ "$(tail -n +2 "$work/a/$study/summary.csv" | wc -l)" = 4 ] || fail "expected 4 rows in summary.csv"
for f in run.json result.json profile.csv consolidated.h5; do
  [ "$(ls "$work/a/$study"/*/$f | wc -l)" = 4 ] || fail "every run has $f"
done
grep -q '"git_commit"' "$work/a/$study"/*/run.json || fail "run.json records provenance"
"$regolith" status "$work/a/$study" | tee "$work/status.txt" | tail -n 1
grep -q "run done: 4" "$work/status.txt" || fail "status shows 4 runs done"

echo "-- --checkpoint-interval overrides the manifest's for the jobs it starts, and changes no run id or table"
"$regolith" run "$manifest" --out "$work/ci" --jobs 2 --threads 1 --checkpoint-interval 0.05 > "$work/ci.log" 2>&1 ||
  { cat "$work/ci.log"; fail "run with --checkpoint-interval"; }
diff <(ls "$work/a/$study") <(ls "$work/ci/$study") || fail "the same run ids with another checkpoint interval"
diff <(tables "$work/a") <(tables "$work/ci") || fail "tables differ with another checkpoint interval"
# The manifest's 1 s would give a run of a few seconds a checkpoint or two; 0.05 s gives dozens.
for log in "$work/ci/$study"/*/log.txt; do
  [ "$(grep -c "checkpoint at step" "$log")" -ge 5 ] || { cat "$log"; fail "$log: checkpoints every 0.05 s"; }
done

echo "-- re-running a finished study does no work"
before=$(stat -c %Y "$work/a/$study"/*/result.json | sort | md5sum)
"$regolith" run "$manifest" --out "$work/a" > "$work/a2.log" 2>&1 || fail "second run"
grep -q "0 job(s) to do" "$work/a2.log" || { cat "$work/a2.log"; fail "expected no work"; }
[ "$before" = "$(stat -c %Y "$work/a/$study"/*/result.json | sort | md5sum)" ] || fail "results were rewritten"

echo "-- --reuse copies another study's finished runs (same ids), and only unfinished runs' stages are made"
sed 's/^name = .*/name = "reuser"/' "$manifest" > "$work/reuser.toml"
mkdir -p "$work/src"
cp -a "$work/a/$study" "$work/src/"
gone=$(ls -d "$work/src/$study"/*/ | head -n 1)
rm -rf "$gone"  # one run the source does not have: made here, with its seed's specimen only
"$regolith" run "$work/reuser.toml" --out "$work/r" --reuse "$work/src/$study" --jobs 2 --threads 1 > "$work/r.log" 2>&1 ||
  { cat "$work/r.log"; fail "run with --reuse"; }
grep -q "reused 3 finished run(s) of " "$work/r.log" || { cat "$work/r.log"; fail "the 3 finished runs are reused"; }
grep -q "2 job(s) to do" "$work/r.log" || { cat "$work/r.log"; fail "only the missing run and its specimen are made"; }
[ "$(ls -d "$work/r/cache"/specimen-* | wc -l)" = 1 ] || fail "one specimen made, for the one run made"
[ "$(grep -l '"reused_from"' "$work/r/reuser"/*/run.json | wc -l)" = 3 ] || fail "the copies say where they came from"
cmp "$work/a/$study/summary.csv" <(sed 's/reuser/'"$study"'/g' "$work/r/reuser/summary.csv") >/dev/null ||
  diff <(awk -F, -v OFS=, '{NF -= 2; print}' "$work/a/$study/summary.csv") \
       <(awk -F, -v OFS=, '{NF -= 2; print}' "$work/r/reuser/summary.csv") || fail "the reused study's table is the reference's"
"$regolith" run "$work/reuser.toml" --out "$work/r" --reuse "$work/a/$study" > "$work/r2.log" 2>&1 || fail "second run with --reuse"
grep -q "reused 0 finished run(s)" "$work/r2.log" || { cat "$work/r2.log"; fail "a run made here is never replaced"; }

# A copy that fails half way (a FIFO in a source run: not a file it can copy) stops the study
# with an error and leaves no half-made copy beside the runs.
mkdir -p "$work/fifo"
cp -a "$work/a/$study" "$work/fifo/"
mkfifo "$(ls -d "$work/fifo/$study"/*/ | tail -n 1)pipe"
if "$regolith" run "$work/reuser.toml" --out "$work/f" --reuse "$work/fifo/$study" > "$work/f.log" 2>&1; then
  cat "$work/f.log"; fail "a failed copy is an error"
fi
[ -z "$(ls -d "$work/f/reuser"/*.reuse.tmp 2>/dev/null)" ] || fail "a failed copy leaves its temporary folder"

echo "-- another thread count gives bit-identical tables"
"$regolith" run "$manifest" --out "$work/t" --jobs 1 --threads 2 > "$work/t.log" 2>&1 || fail "2-thread run"
diff <(tables "$work/a") <(tables "$work/t") || fail "tables differ between 1 and 2 threads"

echo "-- two runners at once on one study share its jobs and leave the reference's tables"
# (as run_queue.sh's two lanes do): a stage the other holds is waited for, a run it holds is left
# to it; neither is a failure.
# Each exits 0, or 4 where it ended while the other still held a run; the later to end sees
# the study complete and exits 0.
"$regolith" run "$manifest" --out "$work/two" --jobs 1 --threads 1 > "$work/two1.log" 2>&1 &
first=$!
rc1=0 rc2=0
"$regolith" run "$manifest" --out "$work/two" --jobs 1 --threads 1 > "$work/two2.log" 2>&1 || rc2=$?
wait "$first" || rc1=$?
for rc in "$rc1" "$rc2"; do
  [ "$rc" = 0 ] || [ "$rc" = 4 ] || { cat "$work/two1.log" "$work/two2.log"; fail "two runners at once (exit $rc1 and $rc2)"; }
done
[ "$rc1" = 0 ] || [ "$rc2" = 0 ] || { cat "$work/two1.log" "$work/two2.log"; fail "the later of two runners sees the study complete"; }
! grep -q "error" "$work/two1.log" "$work/two2.log" || { grep "error" "$work/two1.log" "$work/two2.log"; fail "a job held by the other runner is no error"; }
"$regolith" run "$manifest" --out "$work/two" > "$work/two3.log" 2>&1 || { cat "$work/two3.log"; fail "run after the two"; }
grep -q "0 job(s) to do" "$work/two3.log" || { cat "$work/two1.log" "$work/two2.log"; fail "the two runners left work undone"; }
diff <(tables "$work/a") <(tables "$work/two") || fail "tables differ after two runners at once"
[ -z "$(find "$work/two" -name '*.tmp')" ] || fail "temporary files left behind"

echo "-- a run another process holds is left to it; a stage it holds is waited for, and taken back if let go undone"
cp -a "$work/a" "$work/held"
held_run=$(ls -d "$work/held/$study"/*/ | head -n 1)
rm -rf "$held_run" && mkdir -p "$held_run"
flock "$held_run/.lock" sleep 60 &
holder=$!
sleep 0.5
rc=0
"$regolith" run "$manifest" --out "$work/held" --jobs 1 --threads 1 > "$work/held1.log" 2>&1 || rc=$?
[ "$rc" = 4 ] || { cat "$work/held1.log"; fail "a runner that leaves a held run to its holder exits 4 (got $rc): the study is not complete"; }
grep -q "held by another runner; left to it" "$work/held1.log" || { cat "$work/held1.log"; fail "the held run is named"; }
grep -q "1 held by another runner" "$work/held1.log" || { cat "$work/held1.log"; fail "the summary counts it"; }
[ ! -f "$held_run/result.json" ] || fail "the held run was made anyway"
kill "$holder"; wait "$holder" 2>/dev/null || true
# Seen at once: the run another process holds is the last to start (--jobs 1), and it is named
# held before the first run this runner makes is done (before, it was found only on its turn).
cp -a "$work/a" "$work/early"
ids=$("$regolith" expand "$manifest" | awk '$1 ~ /^[0-9a-f]+$/ && length($1) == 12 {print $1}')
first_id=$(echo "$ids" | head -n 1)
last_id=$(echo "$ids" | tail -n 1)
rm -rf "$work/early/$study/$first_id" "$work/early/$study/$last_id"
mkdir -p "$work/early/$study/$last_id"
flock "$work/early/$study/$last_id/.lock" sleep 60 &
holder=$!
sleep 0.5
rc=0
"$regolith" run "$manifest" --out "$work/early" --jobs 1 --threads 1 > "$work/early.log" 2>&1 || rc=$?
kill "$holder"; wait "$holder" 2>/dev/null || true
[ "$rc" = 4 ] || { cat "$work/early.log"; fail "the runner leaving the held run exits 4 (got $rc)"; }
held_at=$(grep -n "run ${last_id:0:6}.*held by another runner; left to it" "$work/early.log" | head -n 1 | cut -d: -f1)
done_at=$(grep -n "info run ${first_id:0:6}.*: done$" "$work/early.log" | head -n 1 | cut -d: -f1)
[ -n "$held_at" ] && [ -n "$done_at" ] && [ "$held_at" -lt "$done_at" ] ||
  { cat "$work/early.log"; fail "the held run is seen before the other run is made"; }
# A specimen held for 3 s and let go unmade: the runs that need it wait, then it is made here.
# Meanwhile "another runner" finishes every run (the reference's records, copied in): none is
# made again here.
specimen=$(ls -d "$work/a/cache"/specimen-* | head -n 1)
mkdir -p "$work/wait/cache/$(basename "$specimen")"
flock "$work/wait/cache/$(basename "$specimen")/.lock" sleep 3 &
sleep 0.5
"$regolith" run "$manifest" --out "$work/wait" --jobs 2 --threads 1 > "$work/wait.log" 2>&1 &
waiter=$!
sleep 1
cp -a "$work/a/$study"/*/ "$work/wait/$study/"
wait "$waiter" || { cat "$work/wait.log"; fail "a runner that waits for a held specimen"; }
grep -q "held by another runner; waiting for it" "$work/wait.log" || { cat "$work/wait.log"; fail "the held specimen is waited for"; }
grep -q "let go undone by another runner; taking it" "$work/wait.log" || { cat "$work/wait.log"; fail "the let-go specimen is taken back"; }
[ "$(grep -c "info run .*: done by another runner$" "$work/wait.log")" = 4 ] ||
  { cat "$work/wait.log"; fail "runs another runner finished meanwhile are not made again"; }
[ "$(cat "$work/wait/$study"/*/run.json | grep -c '"status": "done"')" = "$(cat "$work/a/$study"/*/run.json | grep -c '"status": "done"')" ] ||
  fail "no run has another attempt"
diff <(tables "$work/a") <(tables "$work/wait") || fail "tables differ after waiting for a held specimen"

echo "-- kill -9 at a random moment, then resume"
delay=$(( 2 + RANDOM % 10 ))  # the study takes ~20 s on 2 cores
setsid "$regolith" run "$manifest" --out "$work/k" --jobs 2 --threads 1 > "$work/k1.log" 2>&1 &
pid=$!
sleep "$delay"
kill -9 -- -"$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
echo "   killed after ${delay} s; checkpoints left: $(find "$work/k" -name checkpoint.h5 | wc -l)"
"$regolith" status "$work/k/$study" | tail -n 1
"$regolith" run "$manifest" --out "$work/k" --jobs 2 --threads 1 > "$work/k2.log" 2>&1 || { cat "$work/k2.log"; fail "resume after kill"; }
diff <(tables "$work/a") <(tables "$work/k") || fail "tables differ after kill -9 and resume"
work_done() { for f in "$1"/cache/*/specimen.json "$1/$study"/*/result.json; do grep -h '"particle_steps"' "$f"; done; }
diff <(work_done "$work/a") <(work_done "$work/k") || fail "a resumed job counts its work once, all segments included"
"$regolith" diff "$work/a/$study/summary.csv" "$work/k/$study/summary.csv" --rtol 0 --atol 0 | tail -n 1

echo "-- Ctrl-C (SIGINT) checkpoints and exits cleanly, then resume"
setsid "$regolith" run "$manifest" --out "$work/c" --jobs 2 --threads 1 > "$work/c1.log" 2>&1 &
pid=$!
sleep $(( 3 + RANDOM % 5 ))
kill -0 "$pid" 2>/dev/null || fail "the study finished before the SIGINT: make it longer"
kill -INT -- -"$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" = 130 ] || { cat "$work/c1.log"; fail "expected exit 130 after SIGINT, got $rc"; }
if grep -rqs '"status": "interrupted"' "$work/c"; then
  [ "$(find "$work/c" -name checkpoint.h5 | wc -l)" -ge 1 ] || fail "interrupted jobs left checkpoints"
else
  echo "   (the SIGINT fell between two jobs: none to interrupt)"
fi
"$regolith" run "$manifest" --out "$work/c" --jobs 2 --threads 1 > "$work/c2.log" 2>&1 || fail "resume after SIGINT"
for log in $(grep -l " interrupted" "$work/c"/cache/*/log.txt "$work/c/$study"/*/log.txt); do
  for line in "resumed from checkpoint.h5" " done"; do
    grep -q "$line" "$log" || { cat "$log"; fail "an interrupted job's log.txt says '$line'"; }
  done
done
for rj in $(grep -l '"status": "interrupted"' "$work/c/$study"/*/run.json); do
  grep -q "started (attempt 2)" "$(dirname "$rj")/log.txt" || fail "an interrupted run's second attempt is logged"
done
diff <(tables "$work/a") <(tables "$work/c") || fail "tables differ after SIGINT and resume"
[ -z "$(find "$work/c" -name '*.tmp')" ] || fail "temporary files left behind"

echo "-- each job's log.txt says, with dates, when it started, on what, and how it ended"
for d in "$work/a/$study"/*/; do
  grep -Eq "^\[20[0-9]{2}-[0-9]{2}-[0-9]{2} [0-9:]{8}\] info run [0-9a-f]+ started \(attempt 1\) by regolith [0-9a-z]+ on .+, [0-9]+ thread\(s\): \{" "$d/log.txt" ||
    { cat "$d/log.txt"; fail "$d: the start is logged"; }
  grep -Eq "info run [0-9a-f]+ done \(attempt 1\)$" "$d/log.txt" || { cat "$d/log.txt"; fail "$d: the end is logged"; }
done
for d in "$work/a"/cache/specimen-*/; do
  grep -q "info specimen [0-9a-f]* done: " "$d/log.txt" || { cat "$d/log.txt"; fail "$d: the stage's end is logged"; }
done

echo "-- a study moved with its records alone resumes (what git keeps of data/records)"
mkdir -p "$work/m"
cp -a "$work/a/$study" "$work/m/"
find "$work/m" \( -name '*.h5' -o -name .lock -o -name progress.json \) -delete  # and no cache/
# All its runs done: status has no stage to make (run would make none).
"$regolith" status "$work/m/$study" > "$work/m0-status.txt"
grep -q "run done: 4  specimen not needed: 2  $" "$work/m0-status.txt" || { cat "$work/m0-status.txt"; fail "status: no stage is needed"; }
ls -d "$work/m/$study"/*/ | tail -n 2 | xargs rm -rf  # two runs had not finished
"$regolith" status "$work/m/$study" > "$work/m1-status.txt"
grep -Eq "run pending: 2  specimen (not needed: 1  specimen )?pending: [12]  $" "$work/m1-status.txt" ||
  { cat "$work/m1-status.txt"; fail "status: the unfinished runs' specimens are pending"; }
kept=$(stat -c '%.9Y %n' "$work/m/$study"/*/result.json)
"$regolith" run "$manifest" --out "$work/m" --jobs 2 --threads 1 > "$work/m.log" 2>&1 || { cat "$work/m.log"; fail "resume from records"; }
[ "$kept" = "$(echo "$kept" | awk '{print $2}' | xargs stat -c '%.9Y %n')" ] || fail "finished runs were rewritten"
[ "$(ls "$work/m/$study"/*/result.json | wc -l)" = 4 ] || fail "the two missing runs were made"
diff <(tables "$work/a") <(tables "$work/m") || fail "tables differ after resuming from records alone"

echo "-- status names the binaries that made the runs; run warns of runs by another binary"
"$regolith" status "$work/m/$study" > "$work/m-status.txt"
grep -Eq "^finished runs by binary: [0-9a-z]+ \(4\)$" "$work/m-status.txt" || { cat "$work/m-status.txt"; fail "status names the one binary"; }
mine=$("$regolith" --version | grep -o 'engine fingerprint [0-9a-f]*' | cut -d' ' -f3)
one=$(ls "$work/m/$study"/*/run.json | head -n 1)
grep -q "\"engine_fingerprint\": \"$mine\"" "$one" || { cat "$one"; fail "run.json carries this binary's engine fingerprint $mine"; }
grep -Eq '"run_engine_fingerprint": "[0-9a-f]{16}"' "$one" || { cat "$one"; fail "run.json carries the engine's fingerprint on the run's own material"; }
# Another binary, whose default-material fingerprint differs but whose fingerprint on the run's
# own material and environment is this binary's: the run's own decides.
sed -i -e 's/"git_commit": "[^"]*"/"git_commit": "feedface0000"/' -e 's/"engine_fingerprint": "[^"]*"/"engine_fingerprint": "00000000000000aa"/' "$one"
"$regolith" run "$manifest" --out "$work/m" > "$work/m2.log" 2>&1 || { cat "$work/m2.log"; fail "re-run"; }
grep -q "1 finished run(s) were made by binary feedfac, not this one ([0-9a-z]*), whose engine steps their own material and environment to this binary's bits" "$work/m2.log" ||
  { cat "$work/m2.log"; fail "a run of another binary is named, and its engine found the same on its own material"; }
"$regolith" status "$work/m/$study" | grep -Eq "^finished runs by binary: .*feedfac \(1\)" || fail "status counts it"

echo "-- a run whose engine fingerprint differs is named as such; so is one made before records had one"
two=$(ls "$work/m/$study"/*/run.json | sed -n 2p)
three=$(ls "$work/m/$study"/*/run.json | sed -n 3p)
four=$(ls "$work/m/$study"/*/run.json | sed -n 4p)
sed -i -e 's/"git_commit": "[^"]*"/"git_commit": "0ther0000000"/' -e 's/"run_engine_fingerprint": "[^"]*"/"run_engine_fingerprint": "00000000000000ff"/' "$two"
sed -i -e 's/"git_commit": "[^"]*"/"git_commit": "01d000000000"/' -e '/"engine_fingerprint"/d' -e '/"run_engine_fingerprint"/d' "$three"
# Made before records carried the run's own fingerprint: judged on the default material alone.
sed -i -e 's/"git_commit": "[^"]*"/"git_commit": "1e9ac0000000"/' -e '/"run_engine_fingerprint"/d' -e 's/"engine_fingerprint": "[^"]*"/"engine_fingerprint": "00000000000000ff"/' "$four"
"$regolith" run "$manifest" --out "$work/m" > "$work/m4.log" 2>&1 || { cat "$work/m4.log"; fail "re-run"; }
grep -q "warning 1 finished run(s) were made by binary 0ther00, whose engine steps their own material and environment to other bits than this binary's ([0-9a-z]*)" "$work/m4.log" ||
  { cat "$work/m4.log"; fail "another engine on the run's own material is named"; }
grep -q "warning 1 finished run(s) were made by binary 1e9ac00, whose engine fingerprint 00000000000000ff is not this binary's ([0-9a-z]*, $mine)" "$work/m4.log" ||
  { cat "$work/m4.log"; fail "another engine on the default material is named"; }
grep -q "warning 1 finished run(s) were made by binary 01d0000, not this one ([0-9a-z]*), before records carried an engine fingerprint" "$work/m4.log" ||
  { cat "$work/m4.log"; fail "a record without a fingerprint is named"; }
"$regolith" status "$work/m/$study" > "$work/m4-status.txt"
grep -Eq "^finished runs by engine fingerprint: 00000000000000aa \(1\) 00000000000000ff \(1\) $mine \(1\) unknown \(1\) \(this binary: $mine\)$" "$work/m4-status.txt" ||
  { cat "$work/m4-status.txt"; fail "status counts the runs by engine fingerprint"; }
grep -Eq "^finished runs by engine against this binary's: other on default material \(1\) other on own material \(1\) same on own material \(1\) unknown \(1\)$" "$work/m4-status.txt" ||
  { cat "$work/m4-status.txt"; fail "status counts the runs by how their engine compares with this binary's"; }

echo "-- each run lists its attempts; one whose process died is kept, as cut off, with its binary"
last=$(ls "$work/m/$study"/*/run.json | tail -n 1)
[ "$(grep -c '"status": "done"' "$last")" = 2 ] || { cat "$last"; fail "a run done at once has one attempt, done"; }
# As a run.json is left when its process is killed mid-run by another binary (top level only).
sed -i -e 's/^  "status": "done"/  "status": "running"/' \
  -e 's/^    "git_commit": "[^"]*"/    "git_commit": "0ldb1nary000"/' "$last"
rm "$(dirname "$last")/result.json"
"$regolith" run "$manifest" --out "$work/m" > "$work/m3.log" 2>&1 || { cat "$work/m3.log"; fail "re-run after a cut-off attempt"; }
[ "$(grep -c '"status": "cut off"' "$last")" = 1 ] || { cat "$last"; fail "the cut-off attempt is listed"; }
grep -B4 '"status": "cut off"' "$last" | grep -q '"git_commit": "0ldb1nary000"' || { cat "$last"; fail "with the binary that ran it"; }
[ "$(grep '"status": ' "$last" | tail -n 2 | head -n 1 | tr -d ' ,')" = '"status":"done"' ] ||
  { cat "$last"; fail "the last attempt is the one that finished it"; }
grep -q '^  "status": "done"' "$last" || fail "the run is done"
grep -q "started (attempt 3)" "$(dirname "$last")/log.txt" || { cat "$(dirname "$last")/log.txt"; fail "the log counts the attempts"; }
diff <(tables "$work/a") <(tables "$work/m") || fail "tables differ after the cut-off run was made again"

echo "-- bad manifests fail before anything runs"
sed 's/^length = 0.06/length = "wide"/' "$manifest" > "$work/bad.toml"
rc=0; "$regolith" run "$work/bad.toml" --out "$work/bad" > "$work/bad.log" 2>&1 || rc=$?
[ "$rc" = 2 ] || fail "bad manifest: exit $rc"
grep -q "bad.toml:[0-9]*: specimen.length: expected a number" "$work/bad.log" || { cat "$work/bad.log"; fail "message names file:line: key"; }
[ ! -e "$work/bad" ] || fail "nothing may run for a bad manifest"

echo "-- an unstable run is reported failed with its cause"
sed 's/^\[output\]/[time]\nstep_fraction = 2.5\nforce_step = true\n\n[output]/; s/^seed = \[1, 2\]/seed = [1]/' "$manifest" > "$work/unstable.toml"
rc=0; "$regolith" run "$work/unstable.toml" --out "$work/u" > "$work/u.log" 2>&1 || rc=$?
[ "$rc" = 1 ] || { cat "$work/u.log"; fail "unstable study: exit $rc"; }
grep -q "unstable integration" "$work/u.log" || { cat "$work/u.log"; fail "the cause is reported"; }
"$regolith" status "$work/u/$study" | grep -q "failed" || fail "status shows the failure"
echo "runner tests: all passed"
