#!/usr/bin/env bash
# The three recipes of docs/scale.md, each with local processes standing in for the nodes: the
# Slurm array script (scripts/cluster/slurm-sweep.sbatch, with the variables Slurm would set), the
# Kubernetes Indexed Job's command (scripts/cluster/k8s-sweep-job.yaml, with the index Kubernetes
# would set) and GNU parallel. Each merge must equal the unsharded sweep (same_sweep.py).
set -u
mhs=$1; here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; fi; }
mkdir -p "$tmp/bin" "$tmp/data"
ln -s "$mhs" "$tmp/bin/mhs"
export PATH="$tmp/bin:$PATH"
mhs lot --layout perpendicular --slots 3 --out "$tmp/data/cases" 2>/dev/null
mhs bench sweep "$tmp/data/cases" --out "$tmp/whole/sweep" 2>/dev/null

# Slurm: tasks 1..3 of an array of 3.
for k in 1 2 3; do
  SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=1 \
    "$root/scripts/cluster/slurm-sweep.sbatch" "$tmp/data/cases" "$tmp/slurm" 2>/dev/null &
done
wait
mhs bench merge "$tmp/slurm/sweep" "$tmp/slurm"/shard-* 2>/dev/null
check 'python3 "$here/same_sweep.py" "$tmp/whole/sweep" "$tmp/slurm/sweep"' "the Slurm recipe's merge differs"

# Kubernetes: the Job's own command, pods 0..3, its volume at $tmp/data.
command=$(python3 -c 'import sys, yaml
job = yaml.safe_load(open(sys.argv[1]))
print(job["spec"]["template"]["spec"]["containers"][0]["command"][2])' "$root/scripts/cluster/k8s-sweep-job.yaml")
check '[ -n "$command" ]' "the Job's command is read from its YAML"
for i in 0 1 2 3; do JOB_COMPLETION_INDEX=$i sh -c "${command//\/data/$tmp/data}" 2>/dev/null & done
wait
mhs bench merge "$tmp/data/out/sweep" "$tmp/data/out"/shard-* 2>/dev/null
check 'python3 "$here/same_sweep.py" "$tmp/whole/sweep" "$tmp/data/out/sweep"' "the Kubernetes recipe's merge differs"

# GNU parallel: 2 jobs at a time over 3 shards.
parallel -j 2 mhs bench sweep "$tmp/data/cases" --shard {}/3 --out "$tmp/gnu/shard-{}" ::: 1 2 3 2>/dev/null
mhs bench merge "$tmp/gnu/sweep" "$tmp/gnu"/shard-* 2>/dev/null
check 'python3 "$here/same_sweep.py" "$tmp/whole/sweep" "$tmp/gnu/sweep"' "the GNU parallel recipe's merge differs"
exit $fail
