#!/usr/bin/python3
"""The cost of Python in the loop, measured in one run (ratios, so the machine's drift cancels):

1. A* on a MovingAI map written in Python (successors and heuristic as Python callables) against
   the same search in C++ (mhs.grid.solve): time per expansion, and the ratio. The expansions are
   the same, state for state, so the ratio is the price of the callbacks.
2. The same Python problem with its successors and heuristic precomputed into dicts: what the
   binding itself costs per expansion (interning states, taking the GIL) when the user's code is
   a lookup.
3. Ctrl-C: the delay from SIGINT to KeyboardInterrupt, in a C++ parking plan and a Python search.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [MAP] [ROUNDS]
"""

import math
import os
import signal
import statistics
import sys
import threading
import time

import mhs

SQRT2 = math.sqrt(2)


def python_grid(text):
    lines = text.splitlines()
    h, w = int(lines[1].split()[1]), int(lines[2].split()[1])
    rows = lines[4:4 + h]

    def free(x, y):
        return 0 <= x < w and 0 <= y < h and rows[y][x] in ".GS"

    def successors(c):
        x, y = c
        out = []
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if (dx or dy) and free(x + dx, y + dy):
                    if dx and dy and not (free(x + dx, y) and free(x, y + dy)):
                        continue
                    out.append(((x + dx, y + dy), SQRT2 if dx and dy else 1.0))
        return out

    return successors


def octile(a, b):
    dx, dy = abs(a[0] - b[0]), abs(a[1] - b[1])
    return max(dx, dy) + (SQRT2 - 1) * min(dx, dy)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    map_path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "../tests/data/movingai/den312d.map")
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    text = open(map_path).read()
    m = mhs.grid.parse_map(text, map_path)
    scen = mhs.grid.load_scen(map_path + ".scen", m)[-10:]  # the longest: most expansions
    successors = python_grid(text)
    # Precomputed: the user's code becomes a dict lookup.
    table = {}
    tabled_h = {}
    longest = scen[-1]
    seen, todo = set(), [longest.start]
    while todo:
        c = todo.pop()
        if c in seen:
            continue
        seen.add(c)
        table[c] = successors(c)
        todo.extend(n for n, _ in table[c])
    goal = longest.goal
    for c in table:
        tabled_h[c] = octile(c, goal)
    cpp_us, py_us, lookup_us, cpp_lookup_us = [], [], [], []
    expansions = 0
    for _ in range(rounds):  # interleaved, so drift hits all three alike
        rows = mhs.grid.solve(m, scen, time_limit=None)
        cpp_exp = sum(r["expansions"] for r in rows)
        cpp_us.append(sum(r["time_us"] for r in rows) / cpp_exp)
        t0, exp = time.perf_counter(), 0
        for s in scen:
            r = mhs.search(s.start, successors, lambda c, g=s.goal: c == g,
                           lambda c, g=s.goal: octile(c, g))
            exp += r.expansions
        py_us.append((time.perf_counter() - t0) * 1e6 / exp)
        expansions = exp
        assert exp == cpp_exp, (exp, cpp_exp)
        last = mhs.grid.solve(m, [longest], time_limit=None)[0]
        cpp_lookup_us.append(last["time_us"] / last["expansions"])
        t0 = time.perf_counter()
        r = mhs.search(longest.start, table.__getitem__, lambda c: c == goal, tabled_h.__getitem__)
        lookup_us.append((time.perf_counter() - t0) * 1e6 / r.expansions)
        assert r.expansions == last["expansions"]
    med = statistics.median
    print(f"map {os.path.basename(map_path)}, {len(scen)} scenarios, {expansions} expansions, "
          f"{rounds} interleaved rounds (medians)")
    print(f"  C++ grid A*                      {med(cpp_us):8.3f} us/expansion")
    print(f"  Python problem, Python code      {med(py_us):8.3f} us/expansion   "
          f"{med(py_us) / med(cpp_us):7.1f} x C++")
    print(f"  Python problem, dict lookups     {med(lookup_us):8.3f} us/expansion   "
          f"{med(lookup_us) / med(cpp_lookup_us):7.1f} x C++ (the longest scenario)")

    def delay(call, after=0.3, trials=5):
        out = []
        for _ in range(trials):
            fired = []
            timer = threading.Timer(after, lambda: (fired.append(time.perf_counter()),
                                                    os.kill(os.getpid(), signal.SIGINT)))
            timer.start()
            try:
                call()
            except KeyboardInterrupt:
                out.append((time.perf_counter() - fired[0]) * 1e3)
            timer.join()
        return med(out)

    case = os.path.join(here, "../tests/data/tpcap/Case7.csv")
    # One way: both ways, the planner solves the case before the signal comes.
    plan_ms = delay(lambda: mhs.parking.plan(case, planner="hybrid-astar", bidirectional=False,
                                             time_limit=600, xy_resolution=0.05, heading_bins=720,
                                             max_expansions=1e9))
    search_ms = delay(lambda: mhs.search(0, lambda n: [(n + 1, 1.0)], lambda n: False,
                                         lambda n: 0.0))
    print(f"Ctrl-C to KeyboardInterrupt (median of 5): parking plan {plan_ms:.1f} ms, "
          f"Python search {search_ms:.1f} ms")

    # Two plans of fixed work (an expansion limit), one after the other and on two threads.
    def one():
        mhs.parking.plan(case, planner="hybrid-astar", time_limit=600, xy_resolution=0.05,
                         heading_bins=720, max_expansions=40000)

    serial, parallel = [], []
    for _ in range(rounds):
        t0 = time.perf_counter()
        one()
        one()
        serial.append(time.perf_counter() - t0)
        threads = [threading.Thread(target=one) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel.append(time.perf_counter() - t0)
    print(f"two parking plans: {med(serial) * 1e3:.0f} ms one after the other, "
          f"{med(parallel) * 1e3:.0f} ms on two threads ({med(serial) / med(parallel):.2f}x)")


if __name__ == "__main__":
    main()
