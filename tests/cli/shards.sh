#!/usr/bin/env bash
# mhs bench sweep --shard K/N and mhs bench merge: for N = 1, 2 and 3, the merged shards equal the
# unsharded sweep (timing fields aside, by same_sweep.py), on a lot and on the TPCAP cases; merges
# of shards that do not belong together fail with a one-line error and write nothing.
set -u
mhs=$1; data=$2; here=$(cd "$(dirname "$0")" && pwd); tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; fi; }
sweep() { "$mhs" bench sweep "$@" 2>/dev/null; }

"$mhs" lot --layout perpendicular --slots 3 --out "$tmp/lot" 2>/dev/null
for input in lot tpcap; do
  src=$tmp/lot; [ $input = tpcap ] && src=$data/tpcap
  opts=(--planners smha,hybrid-astar)
  sweep "$src" "${opts[@]}" --out "$tmp/$input/whole/sweep"
  for n in 1 2 3; do
    dirs=()
    for k in $(seq 1 $n); do
      sweep "$src" "${opts[@]}" --shard $k/$n --out "$tmp/$input/$n/shard$k"
      check '[ -s "$tmp/$input/$n/shard$k/shard.json" ]' "$input: shard $k/$n writes shard.json"
      dirs+=("$tmp/$input/$n/shard$k")
    done
    "$mhs" bench merge "$tmp/$input/$n/merged/sweep" "${dirs[@]}" 2>/dev/null
    check '[ $? = 0 ]' "$input: the merge of $n shards solves every run"
    check 'python3 "$here/same_sweep.py" "$tmp/$input/whole/sweep" "$tmp/$input/$n/merged/sweep"' \
      "$input: $n shards merged differ from the unsharded sweep"
  done
  # Each run in exactly one of the 3 shards.
  runs=$(($(wc -l <"$tmp/$input/whole/sweep/kpis.csv") - 1))
  held=$(cat "$tmp/$input"/3/shard*/kpis.csv | grep -vc '^case,')
  check '[ "$held" = "$runs" ]' "$input: 3 shards hold $held runs of $runs"
done
# A parameter grid crosses its axes into option sets; each set's planners are compared among
# themselves, and its shards merge like any sweep's.
g=$tmp/grid
sweep "$tmp/lot" --planners smha,hybrid-astar --grid w1=1.5,3 --grid w2=2,5 --out "$g/whole/sweep"
check '[ "$(grep -c "^| smha-bidirectional_w1=" "$g/whole/sweep/table.md")" = 4 ]' "grid: one improvement row per option set"
check 'grep -q "^| smha-bidirectional_w1=3_w2=2 | hybrid-astar-bidirectional_w1=3_w2=2 | 6 |" "$g/whole/sweep/table.md"' \
  "grid: a planner is compared with the baseline of its own option set"
for k in 1 2; do
  sweep "$tmp/lot" --planners smha,hybrid-astar --grid w1=1.5,3 --grid w2=2,5 --shard $k/2 --out "$g/shard$k"
done
"$mhs" bench merge "$g/merged/sweep" "$g/shard1" "$g/shard2" 2>/dev/null
check 'python3 "$here/same_sweep.py" "$g/whole/sweep" "$g/merged/sweep"' "grid: 2 shards merged differ from the unsharded sweep"

# Shards are cut by the runs' names, not by the order the files are given in.
cases=$(ls "$tmp"/lot/*.csv | grep -v manifest)
sweep $(echo "$cases" | sort -r) --planners smha --shard 1/2 --out "$tmp/reversed"
sweep $(echo "$cases" | sort) --planners smha --shard 1/2 --out "$tmp/sorted"
check 'diff <(cut -d, -f1,2 "$tmp/reversed/kpis.csv" | sort) <(cut -d, -f1,2 "$tmp/sorted/kpis.csv" | sort) >/dev/null' \
  "a shard's runs depend on the order of the files"

# mhs grid and mhs puzzle: their 3 shards' lines, sorted by index, are the unsharded lines (the
# time column aside).
movingai=$data/movingai
"$mhs" grid "$movingai/arena.map" "$movingai/arena.map.scen" >"$tmp/grid.csv" 2>/dev/null
"$mhs" puzzle "$data/korf100/korf100.txt" --ids 1-7 --planner smha --w1 3 --w2 2 >"$tmp/puzzle.csv" 2>/dev/null
for k in 1 2 3; do
  "$mhs" grid "$movingai/arena.map" "$movingai/arena.map.scen" --shard $k/3 >"$tmp/grid$k.csv" 2>/dev/null
  "$mhs" puzzle "$data/korf100/korf100.txt" --ids 1-7 --planner smha --w1 3 --w2 2 --shard $k/3 \
    >"$tmp/puzzle$k.csv" 2>/dev/null
done
for what in grid:5 puzzle:5; do
  name=${what%%:*}; time_col=${what##*:}
  untimed() { cut -d, -f"1-$((time_col - 1)),$((time_col + 1))-"; }
  check 'diff <(tail -n +2 "$tmp/$name.csv" | untimed) <(tail -qn +2 "$tmp/${name}"[123].csv | sort -t, -k1,1n | untimed) >/dev/null' \
    "$name: 3 shards' lines differ from the unsharded ones"
  check '[ "$(tail -qn +2 "$tmp/${name}1.csv" | wc -l)" -gt 0 ]' "$name: shard 1/3 has lines"
done

expect() {  # expect PATTERN -- command...: exit status 2 and a one-line error matching PATTERN
  local pattern=$1; shift 2
  local err; err=$("$@" 2>&1 >/dev/null); local rc=$?
  if [ "$rc" != 2 ] || ! grep -q -- "$pattern" <<<"$err" || [ "$(wc -l <<<"$err")" -gt 1 ]; then
    echo "FAIL: $* -> rc=$rc, stderr: $err (wanted 2, /$pattern/)"; fail=1
  fi
}
l=$tmp/lot/3
sweep "$tmp/lot" --planners smha,hybrid-astar --w1 3 --shard 2/3 --out "$tmp/w1"
sweep "$tmp/lot" --planners smha,hybrid-astar --shard 2/2 --out "$tmp/half"
for bad in 0/3 4/3 a/3 3 1/0 "1/3/3"; do
  expect "not K/N" -- "$mhs" bench sweep "$tmp/lot" --shard "$bad" --out "$tmp/x"
done
expect "shard 3/3 missing" -- "$mhs" bench merge "$tmp/out" "$l/shard1" "$l/shard2"
expect "shard 2/3 is given twice" -- "$mhs" bench merge "$tmp/out" "$l/shard1" "$l/shard2" "$l/shard2" "$l/shard3"
expect "cut from another sweep.*options differ" -- "$mhs" bench merge "$tmp/out" "$l/shard1" "$tmp/w1" "$l/shard3"
expect "cut from another sweep.*cases differ" -- "$mhs" bench merge "$tmp/out" "$l/shard1" "$tmp/tpcap/3/shard2" "$l/shard3"
expect "cut 2 ways" -- "$mhs" bench merge "$tmp/out" "$l/shard1" "$tmp/half" "$l/shard3"
expect "no shard.json here" -- "$mhs" bench merge "$tmp/out" "$tmp/lot"
echo '{"format": "mhs-sweep-shard/1", "shard": [1' >"$tmp/broken.json"
mkdir "$tmp/broken" && mv "$tmp/broken.json" "$tmp/broken/shard.json"
expect "w1: 0.5 is out of range" -- "$mhs" bench sweep "$tmp/lot" --grid w1=0.5,2 --out "$tmp/x"
expect "margin sets the map" -- "$mhs" bench sweep "$tmp/lot" --grid margin=3,5 --out "$tmp/x"
expect "not NAME=V1,V2" -- "$mhs" bench sweep "$tmp/lot" --grid w1 --out "$tmp/x"
expect "'x' is not a number" -- "$mhs" bench sweep "$tmp/lot" --grid w1=2,x --out "$tmp/x"
expect "not K/N" -- "$mhs" grid "$movingai/arena.map" "$movingai/arena.map.scen" --shard 2/1
expect "not K/N" -- "$mhs" puzzle "$data/korf100/korf100.txt" --shard x
expect "broken/shard.json: not a shard record" -- "$mhs" bench merge "$tmp/out" "$tmp/broken"
check '[ ! -e "$tmp/out" ]' "a failed merge writes nothing"
exit $fail
