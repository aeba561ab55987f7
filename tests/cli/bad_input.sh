#!/usr/bin/env bash
# The mhs tool on bad input: exit status 2 and a one-line message naming the problem.
set -u
mhs=$1; data=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect STATUS PATTERN -- command...
  local want=$1 pattern=$2; shift 3
  local err; err=$("$@" 2>&1 >/dev/null); local rc=$?
  if [ "$rc" != "$want" ] || ! grep -q -- "$pattern" <<<"$err" || { [ "$want" = 2 ] && [ "$(wc -l <<<"$err")" -gt 1 ]; }; then
    echo "FAIL: $* -> rc=$rc, stderr: $err (wanted $want, /$pattern/)"; fail=1
  fi
}
map=$data/movingai/arena.map; scen=$data/movingai/arena.map.scen
expect 2 "cannot open file" -- "$mhs" grid "$tmp/missing.map" "$scen"
printf 'type octile\nheight 3\nwidth 2\nmap\n..\n..\n' >"$tmp/lie.map"
expect 2 "lie.map: map has 2 rows, header says height 3" -- "$mhs" grid "$tmp/lie.map" "$scen"
expect 2 "differs from the map" -- "$mhs" grid "$data/movingai/den312d.map" "$scen"
expect 2 "w1: -3 is out of range" -- "$mhs" grid "$map" "$scen" --w1 -3
expect 2 "w1: 0.5 is out of range" -- "$mhs" grid "$map" "$scen" --w1 0.5
expect 2 "time-limit: 'abc' is not a number" -- "$mhs" grid "$map" "$scen" --time-limit abc
expect 2 "time-limit: 'abc' is not a number" -- "$mhs" plan "$data/tpcap/Case1.csv" --time-limit abc
expect 2 "planner" -- "$mhs" grid "$map" "$scen" --planner dfs
expect 2 "bogus" -- "$mhs" grid "$map" "$scen" --bogus
expect 2 "cannot open output file" -- "$mhs" grid "$map" "$scen" --csv /nonexistent/dir/out.csv
printf '1 50 7\n0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 14\n' >"$tmp/dup.txt"
expect 2 "dup.txt: line 2: duplicate tile 14" -- "$mhs" puzzle "$tmp/dup.txt"
expect 2 "bad id range" -- "$mhs" puzzle "$data/korf100/korf100.txt" --ids 5-x
printf '0 2 1 3 4 5 6 7 8\n' >"$tmp/odd.txt"
expect 1 "unsolvable parity" -- "$mhs" puzzle "$tmp/odd.txt"
case=$data/tpcap/Case1.csv
expect 2 "cannot open file" -- "$mhs" plan "$tmp/missing.csv" --json "$tmp/m.json"
grep -q '"status": "invalid_input"' "$tmp/m.json" || { echo "FAIL: invalid_input JSON not written"; fail=1; }
grep -q '"error"' "$tmp/m.json" || { echo "FAIL: JSON lacks the error field"; fail=1; }
printf 'hello,world\n' >"$tmp/garbage.csv"
expect 2 "garbage.csv: value 1 ('hello') is not a finite number" -- "$mhs" plan "$tmp/garbage.csv"
printf '{"wheelbase": 2.8}' >"$tmp/car.json"
expect 2 "car.json: missing field 'front_overhang'" -- "$mhs" plan "$case" --vehicle "$tmp/car.json"
expect 2 "cannot open output file" -- "$mhs" plan "$case" --json /nonexistent/dir/p.json
expect 2 "w1" -- "$mhs" plan "$case" --w1 0.5
expect 2 "planner" -- "$mhs" plan "$case" --planner rrt
expect 2 "reverse-factor: 'nan' is not a number" -- "$mhs" plan "$case" --reverse-factor nan
expect 2 "max-memory: 'nan' is not a number" -- "$mhs" plan "$case" --max-memory nan
expect 2 "margin: -1 is out of range" -- "$mhs" plan "$case" --margin -1
"$mhs" plan "$case" --json "$tmp/ok.json" --svg "$tmp/ok.svg" 2>/dev/null || { echo "FAIL: plan Case1"; fail=1; }
grep -q '"status": "solved"' "$tmp/ok.json" && grep -q '<svg' "$tmp/ok.svg" || { echo "FAIL: plan outputs"; fail=1; }
"$mhs" plan --help >/dev/null || { echo "FAIL: plan --help"; fail=1; }
"$mhs" grid --help >/dev/null || { echo "FAIL: grid --help"; fail=1; }
"$mhs" puzzle --help >/dev/null || { echo "FAIL: puzzle --help"; fail=1; }
[ $fail = 0 ] && echo "cli bad-input checks passed"
exit $fail
