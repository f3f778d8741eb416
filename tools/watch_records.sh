#!/usr/bin/env bash
# While the calibration studies run, commits each finished run's records as it appears, so a
# session cut short loses none: stages with stage_records.sh, checks the records with
# tests/studies/records_test.sh, and commits them alone. Checks once a minute; logs to stdout.
# Usage: tools/watch_records.sh [REGOLITH]   (default build/bin/regolith)
set -uo pipefail
cd "$(dirname "$0")/.."
regolith=$(realpath "${1:-build/bin/regolith}")
records=data/records
finished() { ls "$records"/*/*/result.json 2>/dev/null | grep -vc /cache/; }
committed() { git ls-files "$records/*/*/result.json" | grep -vc /cache/; }
# "repose 34 of 63": the study's runs in the index (staged or committed) of its manifest's.
count() {
  echo "$1 $(git ls-files "$records/$1/*/result.json" | wc -l) of $("$regolith" status "$records/$1" | head -n 1 | grep -o '[0-9]* runs$' | cut -d' ' -f1)"
}
while true; do
  if [ "$(finished)" -gt "$(committed)" ] && [ ! -f .git/index.lock ]; then
    tools/stage_records.sh "$regolith" > /dev/null 2>&1
    if bash tests/studies/records_test.sh "$regolith" "$records" > /tmp/watch_records_test.log 2>&1; then
      new=$(git diff --cached --name-only | grep result.json | xargs -r -n1 dirname | xargs -r -n1 basename | tr '\n' ' ')
      counts=""
      for study in "$records"/*/; do
        name=$(basename "$study"); [ "$name" = cache ] && continue
        counts+="$(count "$name"), "
      done
      git commit -qm "calibration records: ${new}(${counts%, })" && echo "$(date -u +%FT%TZ) committed ${new}"
    else
      git reset -q -- "$records"
      echo "$(date -u +%FT%TZ) records test failed: /tmp/watch_records_test.log"
    fi
  fi
  sleep 60
done
