#!/usr/bin/env python3
"""Parking as a user runs it, against OMPL's RRTConnect, in one sitting.

Usage: bench/peers/cli_against_rrtconnect.py BUILD_DIR [--peers-csv FILE] CASE.csv...

First runs BUILD_DIR/bench/peers/mhs_ompl_peers on the cases (RRTConnect's median time to its
first solution, among the rest), then one `mhs plan CASE --json OUT` process per plan, with no
other flag, three times per case, and takes the best `time_ms` from the JSON (it covers all the
work after reading the case, in a cold process). Prints, per case, the mhs time, RRTConnect's
and their ratio; then the median of the per-case ratios, the slowest case, and the median mhs
time over RRTConnect's median time. A case RRTConnect did not solve has no ratio. With
--peers-csv, the peers' own table (in-process SMHA* and OMPL's lengths) is written to FILE.
"""
import csv
import io
import json
import os
import statistics
import subprocess
import sys
import tempfile


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__.strip().splitlines()[2])
    build, cases, peers_csv = argv[1], argv[2:], None
    if cases[:1] == ["--peers-csv"] and len(cases) > 2:
        peers_csv, cases = cases[1], cases[2:]
    peers_bin = os.path.join(build, "bench", "peers", "mhs_ompl_peers")
    mhs = os.path.join(build, "apps", "mhs", "mhs")
    for exe in (peers_bin, mhs):
        if not os.access(exe, os.X_OK):
            sys.exit(f"cli_against_rrtconnect: {exe} not found (OMPL peers need libompl-dev)")
    peers = subprocess.run([peers_bin, *cases], capture_output=True, text=True, check=True).stdout
    if peers_csv:
        with open(peers_csv, "w") as f:
            f.write(peers)
    rows = [line for line in peers.splitlines() if line and not line.startswith("#")]
    rrtc = {r["case"]: float(r["rrtc_first_ms"]) for r in csv.DictReader(io.StringIO("\n".join(rows)))}
    print("case,mhs_cli_ms,rrtc_first_ms,ratio")
    times, ratios = {}, []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "plan.json")
        for case in cases:
            name = os.path.splitext(os.path.basename(case))[0]
            best = float("inf")
            for _ in range(3):
                subprocess.run([mhs, "plan", case, "--json", out], capture_output=True)
                with open(out) as f:
                    best = min(best, json.load(f)["kpis"]["time_ms"])
            times[name] = best
            r = rrtc.get(name, float("nan"))
            ratio = best / r if r == r else float("nan")
            if ratio == ratio:
                ratios.append(ratio)
            print(f"{name},{best:.2f},{r:.2f},{ratio:.3f}")
    slowest = max(times, key=times.get)
    solved = [v for v in rrtc.values() if v == v]
    print(f"# median per-case ratio {statistics.median(ratios):.2f} over {len(ratios)} cases; "
          f"median mhs {statistics.median(times.values()):.2f} ms against RRTConnect's median "
          f"{statistics.median(solved):.2f} ms ({statistics.median(times.values()) / statistics.median(solved):.2f}x); "
          f"slowest {slowest} {times[slowest]:.2f} ms")


if __name__ == "__main__":
    main(sys.argv)
