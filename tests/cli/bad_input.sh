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
expect 2 "Case1.csv: min_step: the shortest primitive (2.000000 m) is longer than the longest" -- "$mhs" plan "$case" --max-step 1
"$mhs" plan "$case" --json "$tmp/ok.json" --svg "$tmp/ok.svg" 2>/dev/null || { echo "FAIL: plan Case1"; fail=1; }
grep -q '"status": "solved"' "$tmp/ok.json" && grep -q '<svg' "$tmp/ok.svg" || { echo "FAIL: plan outputs"; fail=1; }
"$mhs" plan --help >/dev/null || { echo "FAIL: plan --help"; fail=1; }
"$mhs" grid --help >/dev/null || { echo "FAIL: grid --help"; fail=1; }
"$mhs" puzzle --help >/dev/null || { echo "FAIL: puzzle --help"; fail=1; }
# The robots: lattice and arm files.
sbpl=$data/sbpl; nav2=$data/nav2
expect 2 "cannot open file" -- "$mhs" lattice "$tmp/none.cfg" --primitives "$sbpl/mprim/pr2.mprim"
printf 'resolution_m: 0.025\nnumberofangles: 2\ntotalnumberofprimitives: 1\nprimID: 0\nstartangle_c: 0\nendpose_c: 1 0 0\nadditionalactioncostmult: 1\nintermediateposes: 2\n0 0 0\n0.025 0 0\n' >"$tmp/half.mprim"
expect 2 "half.mprim: no primitive starts at heading 1" -- "$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$tmp/half.mprim"
head -c 300 "$sbpl/mprim/pr2.mprim" >"$tmp/cut.mprim"
expect 2 "cut.mprim: line" -- "$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$tmp/cut.mprim"
head -c 2000 "$nav2/lattice/diff_5cm_0.5m.json" >"$tmp/cut.json"
expect 2 "cut.json: line" -- "$mhs" lattice "$nav2/maps/depot.yaml" --primitives "$tmp/cut.json" --start 2,2,0 --goal 3,3,0
head -n 12 "$sbpl/nav3d/env1.cfg" >"$tmp/cut.cfg"
expect 2 "cut.cfg: line" -- "$mhs" lattice "$tmp/cut.cfg" --primitives "$sbpl/mprim/pr2.mprim"
printf 'image: depot.pgm\nresolution: 0.05\n' >"$tmp/nokeys.yaml"
expect 2 "nokeys.yaml: missing key 'origin'" -- "$mhs" lattice "$tmp/nokeys.yaml" --primitives "$nav2/lattice/diff_5cm_0.5m.json" --start 1,1,0 --goal 2,2,0
printf 'P6\n1 1\n255\n.' >"$tmp/rgb.pgm"; printf 'image: rgb.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n' >"$tmp/rgb.yaml"
expect 2 "rgb.pgm: not a PGM image" -- "$mhs" lattice "$tmp/rgb.yaml" --primitives "$nav2/lattice/diff_5cm_0.5m.json" --start 1,1,0 --goal 2,2,0
expect 2 "off the map" -- "$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$sbpl/mprim/pr2.mprim" --start 9,9,0
expect 2 "is blocked" -- "$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$sbpl/mprim/pr2.mprim" --goal 0.16,0.01,0
expect 2 "has no start" -- "$mhs" lattice "$nav2/maps/depot.yaml" --primitives "$nav2/lattice/diff_5cm_0.5m.json"
expect 2 "footprint" -- "$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$sbpl/mprim/pr2.mprim" --footprint 1,2,3
expect 2 "give one robot shape" -- "$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$sbpl/mprim/pr2.mprim" --footprint 1,0,0,1,-1,0 --radius 0.1
sed 's/^linkstartangles(degrees): 90.0 0.0 90.0 90.0 0.0 90.0/linkstartangles(degrees): 90.0 0.0/' "$sbpl/robarm/env1_6d.cfg" >"$tmp/arm.cfg"
expect 2 "arm.cfg: line 5: 2 start angles for 6 links" -- "$mhs" arm "$tmp/arm.cfg"
head -n 20 "$sbpl/robarm/env1_6d.cfg" >"$tmp/cutarm.cfg"
expect 2 "cutarm.cfg: line" -- "$mhs" arm "$tmp/cutarm.cfg"
"$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$sbpl/mprim/pr2.mprim" --json "$tmp/l.json" --svg "$tmp/l.svg" 2>/dev/null || { echo "FAIL: lattice env1"; fail=1; }
grep -q '"cost": 8348' "$tmp/l.json" && grep -q '<svg' "$tmp/l.svg" || { echo "FAIL: lattice outputs"; fail=1; }
"$mhs" lattice "$sbpl/nav3d/env1.cfg" --primitives "$sbpl/mprim/pr2.mprim" --start 9,9,0 --json "$tmp/bad.json" 2>/dev/null
grep -q '"status": "invalid_input"' "$tmp/bad.json" || { echo "FAIL: lattice invalid_input JSON"; fail=1; }
"$mhs" arm "$sbpl/robarm/env2_6d.cfg" --json "$tmp/a.json" --svg "$tmp/a.svg" 2>/dev/null || { echo "FAIL: arm env2_6d"; fail=1; }
grep -q '"status": "solved"' "$tmp/a.json" && grep -q '<svg' "$tmp/a.svg" || { echo "FAIL: arm outputs"; fail=1; }
[ $fail = 0 ] && echo "cli bad-input checks passed"
exit $fail
