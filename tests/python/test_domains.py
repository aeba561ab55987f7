"""mhs.grid, mhs.puzzle, mhs.lattice and mhs.arm against the published optima, and as the CLI."""

import json
import math
import subprocess

import numpy as np
import pytest

import mhs


def test_grid_solve_meets_the_movingai_optima(data):
    m = mhs.grid.load_map(str(data / "movingai/den312d.map"))
    assert m.passable.shape == (m.height, m.width)
    scen = mhs.grid.load_scen(str(data / "movingai/den312d.map.scen"), m)[::50]
    for planner in ("astar", "smha", "bidirectional"):
        rows = mhs.grid.solve(m, scen, planner=planner, w1=2 if planner == "smha" else 1, w2=1.5)
        assert all(r["status"] == "solved" and r["within_bound"] for r in rows)
        for s, r in zip(scen, rows):
            assert r["path"][0] == s.start and r["path"][-1] == s.goal
            if planner == "astar":
                assert r["cost"] == pytest.approx(s.optimal, abs=1e-3)


def test_puzzle_solve_meets_korfs_optima(data):
    instances = mhs.puzzle.load(str(data / "korf100/korf100.txt"))
    easy = sorted(instances, key=lambda i: i.ida_nodes)[:3]
    rows = mhs.puzzle.solve(easy, planner="astar")
    for inst, r in zip(easy, rows):
        assert r["status"] == "solved" and r["cost"] == inst.optimal == r["optimal"]
        assert len(r["moves"]) == r["cost"]
    for inst, r in zip(instances[:10], mhs.puzzle.solve(instances[:10], planner="smha", w1=2, w2=2)):
        assert r["status"] == "solved" and inst.optimal <= r["cost"] <= 4 * inst.optimal
    odd = mhs.puzzle.Instance([1, 0, 2, 3, 4, 5, 6, 8, 7])
    assert mhs.puzzle.solve([odd])[0]["unsolvable_parity"]


def test_lattice_plan_returns_sbpls_optimum(data, cli, tmp_path):
    env, prims = str(data / "sbpl/nav3d/env1.cfg"), str(data / "sbpl/mprim/pr2.mprim")
    p = mhs.lattice.plan(env, prims)
    assert p.status == "solved" and p.cost == 8348  # reference_costs.csv
    assert p.path.shape[1] == 3
    out = tmp_path / "lattice.json"
    subprocess.run([cli, "lattice", env, "--primitives", prims, "--json", str(out)], check=True,
                   capture_output=True)
    a, b = json.loads(out.read_text()), json.loads(p.to_json())
    for doc in (a, b):
        doc["kpis"].pop("time_ms")
    assert a == b


def read_pgm(path):
    """A P5 PGM as (width, height, bytes), rows top first; written here, apart from mhs."""
    raw = path.read_bytes()
    fields, pos = [], 2
    while len(fields) < 3:
        while raw[pos:pos + 1].isspace():
            pos += 1
        if raw[pos:pos + 1] == b"#":
            pos = raw.index(b"\n", pos) + 1
            continue
        end = pos
        while not raw[end:end + 1].isspace():
            end += 1
        fields.append(int(raw[pos:end]))
        pos = end
    w, h, _ = fields
    return w, h, raw[pos + 1:pos + 1 + w * h]


def test_lattice_on_a_ros_map_with_nav2_primitives(data):
    # tb3_sandbox.yaml: 5 cm cells, origin (-10, -10), negate 0, occupied above 0.65.
    w, h, pixels = read_pgm(data / "nav2/maps/tb3_sandbox.pgm")
    res, ox, oy, radius = 0.05, -10.0, -10.0, 0.15
    occupied = {(i % w, i // w) for i, v in enumerate(pixels) if (255 - v) / 255 > 0.65}
    assert occupied
    p = mhs.lattice.plan(str(data / "nav2/maps/tb3_sandbox.yaml"),
                         str(data / "nav2/lattice/diff_5cm_0.5m.json"),
                         start=(-2.0, -0.5, 0.0), goal=(1.5, 0.5, 0.0), radius=radius)
    assert p.status == "solved" and not p.resampled
    assert math.hypot(*(p.path[0][:2] - (-2.0, -0.5))) < res
    assert math.hypot(*(p.path[-1][:2] - (1.5, 0.5))) < res
    assert p.path_length_m >= math.hypot(3.5, 1.0)

    def disk_free(x, y):
        # Every occupied pixel whose square comes within the radius of (x, y) blocks it.
        cx, cy = (x - ox) / res, (h - 1) - (y - oy) / res  # pixel column, and row from the top
        reach = radius / res + 1
        for px in range(int(cx - reach), int(cx + reach) + 1):
            for py in range(int(cy - reach), int(cy + reach) + 1):
                if (px, py) not in occupied:
                    continue
                # The pixel's square, in map coordinates, and its nearest point to (x, y).
                x0, y0 = ox + px * res, oy + (h - 1 - py) * res
                nx, ny = min(max(x, x0), x0 + res), min(max(y, y0), y0 + res)
                if math.hypot(x - nx, y - ny) < radius:
                    return False
        return True

    for a, b in zip(p.path, p.path[1:]):
        for t in (0.0, 0.25, 0.5, 0.75):
            assert disk_free(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
    assert disk_free(*p.path[-1][:2])


def test_arm_plan(data):
    p = mhs.arm.plan(str(data / "sbpl/robarm/env1_6d.cfg"))
    assert p.status == "solved" and p.path.shape[1] == len(p.links) == 6
    assert p.cost == len(p.path) - 1
    assert json.loads(p.to_json())["status"] == "solved"
    # SMHA* races a partner search (the other queue schedule at w1 = w2 = 2); anytime plans do not.
    assert p.race["partner"] == {"w1": 2.0, "w2": 2.0, "schedule": "dts"}
    assert p.race["winner"] in ("asked", "partner")
    assert json.loads(p.to_json())["race"] == p.race
    assert mhs.arm.plan(str(data / "sbpl/robarm/env1_6d.cfg"), anytime=True, time_limit=1).race is None
    assert p.trees is None


def test_arm_plan_by_the_trees_from_both_ends(data):
    # The race leaves arm282_6 in a local minimum; after half the limit the trees plan it.
    p = mhs.arm.plan(str(data / "generated_arms/arm282_6.cfg"), time_limit=1)
    assert p.status == "solved" and p.trees["found"] and p.trees["samples"] > 0
    assert p.bound == float("inf") and p.cost == len(p.path) - 1
    doc = json.loads(p.to_json())
    assert doc["bound"] is None and doc["trees"] == p.trees


def test_anytime_lattice_and_arm_plans_converge_to_the_optimum(data, tmp_path):
    env, prims = str(data / "sbpl/nav3d/env1.cfg"), str(data / "sbpl/mprim/pr2.mprim")
    # Three links round a wall: small enough for A* to prove the arm's optimum.
    rows = ["0 0 0 1 0 0 0 0 0 0 0 0" if 3 <= y <= 7 else " ".join(["0"] * 12) for y in range(12)]
    arm = tmp_path / "wall.cfg"
    arm.write_text("environmentsize(meters): 12.0 12.0\ndiscretization(cells): 12 12\nbasex(cells): 6\n"
                   "linklengths(meters): 3.0 2.0 2.0\nlinkstartangles(degrees): 90 90 0\n"
                   "endeffectorgoal(cells): 1 6\nenvironment:\n" + "\n".join(rows) + "\n")
    arm = str(arm)
    exact = mhs.arm.plan(arm, planner="astar")
    assert exact.status == "solved"
    optimal_arm = exact.cost
    runs = [(lambda **kw: mhs.lattice.plan(env, prims, w1=2, w2=2, **kw), 8348),  # SBPL's optimum
            (lambda **kw: mhs.arm.plan(arm, w1=3, w2=2, **kw), optimal_arm)]
    for plan, optimal in runs:
        for planner, anytime in (("smha", True), ("imha", True), ("arastar", False), ("wastar", True)):
            p = plan(planner=planner, anytime=anytime, time_limit=5)
            costs = [s["cost"] for s in p.solutions]
            assert p.status == "solved" and len(costs) >= 1, planner
            assert costs == sorted(costs, reverse=True)
            for s in p.solutions:
                assert optimal - 1e-9 <= s["cost"] <= s["bound"] * optimal + 1e-9
            assert p.cost == costs[-1] == pytest.approx(optimal) and p.bound == 1.0
    with pytest.raises(mhs.InputError, match="schedule"):
        mhs.lattice.plan(env, prims, schedule="fastest")


def test_lattice_and_arm_telemetry_match_their_json(data, cli, tmp_path):
    env, prims = str(data / "sbpl/nav3d/env1.cfg"), str(data / "sbpl/mprim/pr2.mprim")
    arm = str(data / "sbpl/robarm/env1_6d.cfg")
    # The lattice expands every state of its path but the last; the arm's path lists every state
    # (its shots' walks were not expanded: -1).
    for plan, queues, lowest in ((lambda **kw: mhs.lattice.plan(env, prims, planner="smha", w1=2, w2=2, **kw), 3, 0),
                                 (lambda **kw: mhs.arm.plan(arm, **kw), 6, -1)):
        assert plan().telemetry is None
        p = plan(telemetry=True)
        t = p.telemetry
        assert p.status == "solved" and len(t["queues"]) == len(p.kpis["expansions_per_queue"]) == queues
        assert t["expansions_over_time"][-1]["expansions"] == p.kpis["expansions_per_queue"]
        assert len(t["path_queues"]) == 1
        assert lowest == 0 or len(t["path_queues"][0]) == len(p.path)
        assert all(lowest <= q < queues for q in t["path_queues"][0][:-1])
        assert json.loads(p.to_json())["telemetry"]["path_queues"] == t["path_queues"]
    out = tmp_path / "lattice.json"
    subprocess.run([cli, "lattice", env, "--primitives", prims, "--planner", "smha", "--w1", "2",
                    "--w2", "2", "--telemetry", "--json", str(out)], check=True, capture_output=True)
    assert json.loads(out.read_text())["telemetry"]["queues"][0] == "relaxed 2D (anchor)"


def test_a_small_memory_budget_stops_every_robot_and_the_peak_is_reported(data):
    budget = int(0.0001 * 2**30)
    case = str(data / "tpcap/Case9.csv")
    env, prims = str(data / "sbpl/nav3d/cubicle-25mm-inflated-env.cfg"), str(data / "sbpl/mprim/pr2.mprim")
    arm = str(data / "sbpl/robarm/env2_6d.cfg")
    plans = [lambda **kw: mhs.parking.plan(case, **kw),
             lambda **kw: mhs.lattice.plan(env, prims, planner="smha", **kw),
             lambda **kw: mhs.arm.plan(arm, **kw)]
    for plan in plans:
        full = plan()
        assert full.status == "solved" and full.kpis["peak_memory_bytes"] > 0
        small = plan(max_memory=0.0001)
        assert small.status == "stopped" and small.stopped_by == "memory_limit"
        # The search stops before the expansion that would start past the budget.
        assert budget <= small.kpis["peak_memory_bytes"] <= budget + 8192
