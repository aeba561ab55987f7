"""mhs.parking: the contract, equality with `mhs plan`, custom heuristic queues, lots and sweeps."""

import json
import math
import subprocess

import numpy as np
import pytest

import mhs
from car_check import problems


def test_plan_contract(data):
    p = mhs.parking.plan(str(data / "tpcap/Case1.csv"), planner="smha", bidirectional=True,
                         time_limit=10.0)
    assert p.status == "solved"
    assert isinstance(p.path, np.ndarray) and p.path.ndim == 2 and p.path.shape[1] == 4
    assert set(np.unique(p.path[:, 3])) <= {1.0, -1.0}
    assert set(p.kpis) == {"expanded_states", "iterations", "time_ms", "path_length_m", "peak_memory_bytes",
                           "reverse_length_m", "direction_changes", "expansions_per_queue"}
    doc = json.loads(p.to_json())
    assert doc["status"] == "solved" and doc["planner"] == "smha-bidirectional"
    np.testing.assert_allclose(np.array(doc["path"]), p.path)
    steps = np.hypot(np.diff(p.path[:, 0]), np.diff(p.path[:, 1]))
    assert p.kpis["path_length_m"] == pytest.approx(steps.sum())
    assert problems(p, p.scenario) == []


@pytest.mark.parametrize("case,args", [
    ("Case1", {}),
    ("Case2", {"bidirectional": True}),
    ("Case3", {"planner": "imha", "w1": 1.5, "w2": 3.0}),
    ("Case5", {"planner": "hybrid-astar", "reverse_factor": 2.0}),
])
def test_same_plan_as_the_cli(data, cli, tmp_path, case, args):
    path = str(data / f"tpcap/{case}.csv")
    flags = []
    for k, v in args.items():
        flags += [f"--{k.replace('_', '-')}"] if v is True else [f"--{k.replace('_', '-')}", str(v)]
    out = tmp_path / "plan.json"
    subprocess.run([cli, "plan", path, "--json", str(out)] + flags, check=False,
                   capture_output=True)
    from_cli = json.loads(out.read_text())
    from_python = json.loads(mhs.parking.plan(path, **args).to_json())
    for doc in (from_cli, from_python):
        doc["kpis"].pop("time_ms")
    assert from_python == from_cli


def test_the_planner_chooses_the_direction_unless_told(data):
    case = str(data / "tpcap/Case9.csv")
    chosen = mhs.parking.plan(case)
    assert json.loads(chosen.to_json())["planner"] == "smha-bidirectional"
    both = mhs.parking.plan(case, bidirectional=True)
    one = mhs.parking.plan(case, bidirectional=False)
    assert json.loads(one.to_json())["planner"] == "smha"
    np.testing.assert_array_equal(chosen.path, both.path)
    assert mhs.parking.plan(case, bidirectional=None).kpis["expanded_states"] == \
        both.kpis["expanded_states"] != one.kpis["expanded_states"]
    anytime = mhs.parking.plan(str(data / "tpcap/Case1.csv"), anytime=True, time_limit=0.3)
    assert anytime.status == "solved" and json.loads(anytime.to_json())["planner"] == "smha"


def test_a_scenario_object_plans_as_its_file(data):
    s = mhs.parking.load(data / "tpcap/Case1.csv")
    assert s.start[0] == pytest.approx(float((data / "tpcap/Case1.csv").read_text().split(",")[0]))
    a = mhs.parking.plan(s)
    b = mhs.parking.plan(data / "tpcap/Case1.csv")
    np.testing.assert_array_equal(a.path, b.path)


def test_a_custom_heuristic_is_one_more_queue(data):
    s = mhs.parking.load(data / "tpcap/Case2.csv")
    gx, gy, _ = s.goal
    calls = []

    def euclid(x, y, theta):
        calls.append((x, y, theta))
        return math.hypot(x - gx, y - gy)

    p = mhs.parking.plan(s, heuristics=[euclid], w1=2.0, w2=5.0)
    assert p.status == "solved"
    assert len(p.kpis["expansions_per_queue"]) == 4  # anchor, two built-in queues, euclid's
    assert p.kpis["expansions_per_queue"][3] > 0
    assert calls and all(math.isfinite(c[0]) for c in calls)
    # The heuristic is asked in the file's coordinates: near the case, not near the origin.
    xs = [c[0] for c in calls]
    assert min(xs) > min(s.start[0], gx) - 60 and max(xs) < max(s.start[0], gx) + 60
    assert problems(p, s) == []


def test_two_custom_heuristics_and_imha(data):
    s = mhs.parking.load(data / "tpcap/Case1.csv")
    gx, gy, _ = s.goal
    p = mhs.parking.plan(s, planner="imha", heuristics=[
        lambda x, y, t: math.hypot(x - gx, y - gy), lambda x, y, t: abs(x - gx) + abs(y - gy)])
    assert p.status == "solved" and len(p.kpis["expansions_per_queue"]) == 5
    assert problems(p, s) == []


def test_lot_and_sweep(tmp_path):
    cases = mhs.parking.lot(layout="parallel", slots=4)
    assert [c.name for c in cases[:2]] == ["parallel_enter_1", "parallel_exit_1"]
    assert len(cases) == 8 and cases[0].scenario.obstacles
    for c in cases:
        (tmp_path / f"{c.name}.csv").write_text(c.csv)
    rows = mhs.parking.sweep([c.scenario for c in cases[:2]], planners=["hybrid-astar", "smha"],
                             jobs=2, time_limit=5.0)
    assert [(r["case"], r["planner"]) for r in rows] == [
        ("parallel_enter_1", "hybrid-astar-bidirectional"), ("parallel_enter_1", "smha-bidirectional"),
        ("parallel_exit_1", "hybrid-astar-bidirectional"), ("parallel_exit_1", "smha-bidirectional")]
    assert all(r["status"] == "solved" for r in rows)
    from_dir = mhs.parking.sweep(tmp_path, planners=["smha"], time_limit=5.0)
    assert [r["case"] for r in from_dir][:3] == ["parallel_enter_1", "parallel_enter_2",
                                                  "parallel_enter_3"]
    single = mhs.parking.plan(cases[0].scenario, time_limit=5.0)
    assert rows[1]["path_length_m"] == pytest.approx(single.kpis["path_length_m"])


def test_settings_table_matches_the_defaults():
    names = {s["name"]: s for s in mhs.parking.SETTINGS}
    assert names["w1"]["default"] == 2.0 and names["w2"]["default"] == 5.0
    assert names["time_limit"]["range"] == (0.001, 1e6)


def test_plot_draws_a_plan(data, tmp_path):
    pytest.importorskip("matplotlib")
    import mhs.plot
    p = mhs.parking.plan(data / "tpcap/Case1.csv", record_expansions=True)
    ax = mhs.plot.plan(p, show_expanded=True)
    assert len(ax.patches) >= len(p.scenario.obstacles) + 2
    ax.figure.savefig(tmp_path / "plan.png")
    assert (tmp_path / "plan.png").stat().st_size > 1000


def test_an_anytime_plan_lists_its_solutions(data):
    p = mhs.parking.plan(data / "tpcap/Case1.csv", anytime=True, time_limit=2.0)
    assert p.status == "solved" and p.solutions
    costs = [s["cost"] for s in p.solutions]
    assert costs == sorted(costs, reverse=True)
    assert all(s["bound"] >= 1.0 for s in p.solutions)
    assert json.loads(p.to_json())["solutions"] == p.solutions
    assert problems(p, p.scenario) == []


def test_telemetry_adds_up_and_matches_the_cli(data, cli, tmp_path):
    case = str(data / "tpcap/Case7.csv")
    p = mhs.parking.plan(case, telemetry=True)
    t = p.telemetry
    assert mhs.parking.plan(case).telemetry is None
    assert t["queues"][0] == "h_rs (anchor)" and len(t["queues"]) == len(p.kpis["expansions_per_queue"])
    samples = t["expansions_over_time"]
    assert samples[-1]["expansions"] == p.kpis["expansions_per_queue"]
    assert all(a["time_ms"] <= b["time_ms"] for a, b in zip(samples, samples[1:]))
    assert all(0 <= q < len(t["queues"]) for leg in t["path_queues"] for q in leg[:-1])
    out = tmp_path / "t.json"
    subprocess.run([cli, "plan", case, "--telemetry", "--json", str(out)], check=True,
                   capture_output=True)
    doc = json.loads(out.read_text())["telemetry"]
    assert doc["queues"] == t["queues"] and doc["path_queues"] == t["path_queues"]
    assert [s["expansions"] for s in doc["expansions_over_time"]] == [s["expansions"] for s in samples]
    assert json.loads(p.to_json())["telemetry"]["path_queues"] == t["path_queues"]
