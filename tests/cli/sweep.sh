#!/usr/bin/env bash
# mhs lot and mhs bench sweep: the files they write, a sweep on 2 threads identical to a serial
# one (time fields aside), and their errors on bad input.
set -u
mhs=$1; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; fi; }

"$mhs" lot --layout perpendicular --slots 4 --out "$tmp/lot" 2>/dev/null
check '[ "$(ls "$tmp"/lot/*.csv | wc -l)" = 9 ]' "lot writes 8 cases and a manifest"
check 'grep -q "^perpendicular_exit_4.csv,perpendicular,exit,4,D,1$" "$tmp/lot/manifest.csv"' "manifest row of slot 4"

for jobs in 1 2; do
  "$mhs" bench sweep "$tmp/lot" --planners hybrid-astar,smha --bidirectional --jobs $jobs --out "$tmp/s$jobs" 2>"$tmp/err$jobs"
  check '[ $? = 0 ]' "sweep --jobs $jobs solves every run"
done
check 'grep -q "^sweep 16/16: " "$tmp/err2"' "progress is one plain line per run when stderr is not a terminal"
for f in kpis.csv table.md improvements.svg; do check '[ -s "$tmp/s2/$f" ]' "sweep writes $f"; done
check '[ "$(ls "$tmp"/s2/plans | wc -l)" = 16 ]' "one plan JSON per run"
check '[ "$(ls "$tmp"/s2/pictures | wc -l)" = 2 ]' "pictures of the first case, one per planner"
check 'grep -q "smha-bidirectional | hybrid-astar-bidirectional | 8 |" "$tmp/s2/table.md"' "improvement row"
# Identical results on 1 and 2 threads: every plan, and every KPI except the time column.
for f in "$tmp"/s1/plans/*.json; do
  check 'diff <(grep -v "\"time_ms\"" "$f") <(grep -v "\"time_ms\"" "$tmp/s2/plans/$(basename "$f")") >/dev/null' "$(basename "$f") differs with --jobs 2"
done
check 'diff <(cut -d, -f1-6,8- "$tmp/s1/kpis.csv") <(cut -d, -f1-6,8- "$tmp/s2/kpis.csv") >/dev/null' "kpis.csv differs with --jobs 2"

expect() {  # expect PATTERN -- command...: exit status 2 and a one-line error matching PATTERN
  local pattern=$1; shift 2
  local err; err=$("$@" 2>&1 >/dev/null); local rc=$?
  if [ "$rc" != 2 ] || ! grep -q -- "$pattern" <<<"$err" || [ "$(wc -l <<<"$err")" -gt 1 ]; then
    echo "FAIL: $* -> rc=$rc, stderr: $err (wanted 2, /$pattern/)"; fail=1
  fi
}
mkdir "$tmp/empty"
expect "cannot open file" -- "$mhs" bench sweep "$tmp/missing.csv" --out "$tmp/x"
expect "empty: no case files" -- "$mhs" bench sweep "$tmp/empty" --out "$tmp/x"
expect "unknown planner 'rrt'" -- "$mhs" bench sweep "$tmp/lot" --planners smha,rrt --out "$tmp/x"
expect "jobs" -- "$mhs" bench sweep "$tmp/lot" --jobs 0
expect "slots" -- "$mhs" lot --slots 0 --out "$tmp/x"
expect "aisle: 2 is out of range" -- "$mhs" lot --aisle 2 --out "$tmp/x"
printf 'file,layout\nnot_there.csv,parallel\n' >"$tmp/empty/manifest.csv"
expect "not_there.csv: cannot open file" -- "$mhs" bench sweep "$tmp/empty" --out "$tmp/x"
[ $fail = 0 ] && echo "lot and sweep checks passed"
exit $fail
