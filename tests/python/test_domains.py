"""mhs.grid, mhs.puzzle, mhs.lattice and mhs.arm against the published optima, and as the CLI."""

import json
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


def test_lattice_on_a_ros_map_with_nav2_primitives(data):
    maps = sorted((data / "nav2/maps").glob("*.yaml"))
    prims = sorted((data / "nav2/lattice").rglob("*.json"))
    assert maps and prims
    p = mhs.lattice.plan(str(maps[0]), str(prims[0]), start=(0.0, 0.0, 0.0), goal=(0.5, 0.0, 0.0),
                         radius=0.1, time_limit=5)
    assert p.status in ("solved", "no_solution", "invalid_input")
    assert isinstance(p.to_json(), str)


def test_arm_plan(data):
    p = mhs.arm.plan(str(data / "sbpl/robarm/env1_6d.cfg"))
    assert p.status == "solved" and p.path.shape[1] == len(p.links) == 6
    assert p.cost == len(p.path) - 1
    assert json.loads(p.to_json())["status"] == "solved"


def test_a_small_memory_budget_stops_every_robot_and_the_peak_is_reported(data):
    budget = int(0.0001 * 2**30)
    case = str(data / "tpcap/Case7.csv")
    env, prims = str(data / "sbpl/nav3d/cubicle-25mm-inflated-env.cfg"), str(data / "sbpl/mprim/pr2.mprim")
    arm = str(data / "sbpl/robarm/env1_20d.cfg")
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
