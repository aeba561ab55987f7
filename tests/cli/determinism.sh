#!/usr/bin/env bash
# The same case planned twice gives byte-identical JSON once the time field is removed.
set -u
mhs=$1; data=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
for planner in smha imha hybrid-astar; do
  for extra in "--one-way" "--bidirectional"; do
    "$mhs" plan "$data/tpcap/Case6.csv" --planner $planner $extra --json "$tmp/a.json" 2>/dev/null
    "$mhs" plan "$data/tpcap/Case6.csv" --planner $planner $extra --json "$tmp/b.json" 2>/dev/null
    if ! diff <(grep -v '"time_ms"' "$tmp/a.json") <(grep -v '"time_ms"' "$tmp/b.json") >/dev/null; then
      echo "FAIL: $planner $extra differs between runs"; fail=1
    fi
  done
done
[ $fail = 0 ] && echo "determinism checks passed"
exit $fail
