#!/usr/bin/env bash
# Limits: every planner stops within 10% of --time-limit, honours --max-expansions and
# --max-memory, and says which limit stopped it (exit 1, JSON still written).
set -u
mhs=$1; data=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
case7=$data/tpcap/Case7.csv  # not solved: every planner runs into its limit
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d.get('stopped_by',''), d['kpis']['time_ms'], d['kpis']['expanded_states'])" "$1"; }
for planner in smha imha hybrid-astar; do
  "$mhs" plan "$case7" --planner $planner --time-limit 1 --json "$tmp/t.json" 2>/dev/null; rc=$?
  read -r why ms n < <(field "$tmp/t.json")
  if [ $rc != 1 ] || [ "$why" != time_limit ] || ! python3 -c "import sys; sys.exit(0 if 1000 <= $ms <= 1100 else 1)"; then
    echo "FAIL: $planner --time-limit 1: rc=$rc stopped_by=$why time_ms=$ms"; fail=1
  fi
  "$mhs" plan "$case7" --planner $planner --max-expansions 500 --json "$tmp/e.json" 2>/dev/null
  read -r why ms n < <(field "$tmp/e.json")
  [ "$why" = expansion_limit ] && [ "$n" -le 500 ] || { echo "FAIL: $planner --max-expansions: $why $n"; fail=1; }
  "$mhs" plan "$case7" --planner $planner --max-memory 0.002 --json "$tmp/m.json" 2>/dev/null
  read -r why ms n < <(field "$tmp/m.json")
  [ "$why" = memory_limit ] || { echo "FAIL: $planner --max-memory: $why"; fail=1; }
done
# Puzzle: the CSV's own time column against the limit (the grid command shares the engines).
for planner in astar smha imha; do
  line=$("$mhs" puzzle "$data/korf100/korf100.txt" --ids 88 --planner $planner --time-limit 1 2>"$tmp/err" | tail -1); rc=$?
  ms=$(cut -d, -f5 <<<"$line")
  if ! grep -q "stopped by time_limit" "$tmp/err" || ! python3 -c "import sys; sys.exit(0 if 1000 <= $ms <= 1100 else 1)"; then
    echo "FAIL: puzzle $planner --time-limit 1: $line $(cat "$tmp/err")"; fail=1
  fi
done
[ $fail = 0 ] && echo "limit checks passed"
exit $fail
