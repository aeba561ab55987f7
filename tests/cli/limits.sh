#!/usr/bin/env bash
# Limits: every planner stops within 10% of --time-limit, honours --max-expansions and
# --max-memory, and says which limit stopped it (exit 1, JSON still written).
set -u
mhs=$1; data=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
# Case 11 with its goal in a room whose door (1.5 m) is narrower than the car (1.94 m): no path,
# but the 2D table sees one through the door, so every planner searches on into its limit.
door=$tmp/door.csv
python3 - "$data/tpcap/Case11.csv" >"$door" <<'PY'
import math, sys
v = [float(t) for t in open(sys.argv[1]).read().split(",")]
m = int(v[6]); counts = [int(t) for t in v[7:7 + m]]; xy = v[7 + m:]
polys, k = [], 0
for n in counts:
    polys.append([(xy[k + 2 * i], xy[k + 2 * i + 1]) for i in range(n)]); k += 2 * n
xf, yf, tf = v[3:6]; c, s = math.cos(tf), math.sin(tf)
def box(a0, a1, b0, b1):  # a rectangle in the goal's frame (a forward, b left)
    return [(xf + a * c - b * s, yf + a * s + b * c) for a, b in ((a0, b0), (a1, b0), (a1, b1), (a0, b1))]
rear, front, side, wall, door = -0.929 - 1.2, 3.76 + 1.2, 0.971 + 1.2, 0.3, 0.75
polys += [box(rear - wall, rear, -side - wall, side + wall), box(rear, front, -side - wall, -side),
          box(rear, front, side, side + wall), box(front, front + wall, -side - wall, -door),
          box(front, front + wall, door, side + wall)]
out = v[:6] + [len(polys)] + [len(p) for p in polys] + [q for p in polys for pt in p for q in pt]
print(",".join(repr(float(z)) for z in out))
PY
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d.get('stopped_by',''), d['kpis']['time_ms'], d['kpis']['expanded_states'])" "$1"; }
for planner in smha imha hybrid-astar; do
  "$mhs" plan "$door" --planner $planner --time-limit 1 --json "$tmp/t.json" 2>/dev/null; rc=$?
  read -r why ms n < <(field "$tmp/t.json")
  if [ $rc != 1 ] || [ "$why" != time_limit ] || ! python3 -c "import sys; sys.exit(0 if 1000 <= $ms <= 1100 else 1)"; then
    echo "FAIL: $planner --time-limit 1: rc=$rc stopped_by=$why time_ms=$ms"; fail=1
  fi
  "$mhs" plan "$door" --planner $planner --max-expansions 500 --json "$tmp/e.json" 2>/dev/null
  read -r why ms n < <(field "$tmp/e.json")
  [ "$why" = expansion_limit ] && [ "$n" -le 500 ] || { echo "FAIL: $planner --max-expansions: $why $n"; fail=1; }
  "$mhs" plan "$door" --planner $planner --max-memory 0.002 --json "$tmp/m.json" 2>/dev/null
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
