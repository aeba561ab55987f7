"""What users rely on: exceptions from callbacks come back as themselves, Ctrl-C stops a search,
two threads plan at once, and bad input raises mhs.InputError naming the file."""

import math
import os
import signal
import threading
import time
import traceback

import pytest

import mhs


class Oops(Exception):
    pass


def failing_heuristic(x, y, theta):
    raise Oops("from the heuristic")


def test_an_exception_in_a_parking_heuristic_comes_back_as_itself(data):
    case = str(data / "tpcap/Case1.csv")
    with pytest.raises(Oops, match="from the heuristic") as info:
        mhs.parking.plan(case, heuristics=[failing_heuristic])
    assert "failing_heuristic" in "".join(traceback.format_tb(info.value.__traceback__))
    assert mhs.parking.plan(case).status == "solved"  # the next call works


def test_an_exception_in_a_successor_callback_comes_back_as_itself():
    def successors(n):
        if n == 50:
            raise KeyError("state 50")
        return [(n + 1, 1.0)]

    with pytest.raises(KeyError, match="state 50"):
        mhs.search(0, successors, lambda n: n == 100, lambda n: 100 - n)
    with pytest.raises(ZeroDivisionError):
        mhs.search(0, lambda n: [(n + 1, 1.0)], lambda n: n == 5, lambda n: 1 / (3 - n))
    assert mhs.search(0, lambda n: [(n + 1, 1.0)], lambda n: n == 5, lambda n: 0).cost == 5


def interrupt_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_python_search():
    interrupt_after(0.2)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        mhs.search(0, lambda n: [(n + 1, 1.0), (n + 2, 1.0)], lambda n: False, lambda n: 0.0)
    assert time.monotonic() - t0 < 5.0  # the delay itself is measured in docs/benchmarks.md


def test_ctrl_c_stops_a_parking_plan(data):
    # A fine lattice of short primitives with one-way Hybrid A* takes far longer than the
    # interrupt's delay (20 s).
    interrupt_after(0.3)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        mhs.parking.plan(str(data / "tpcap/Case7.csv"), planner="hybrid-astar", time_limit=600,
                         xy_resolution=0.05, heading_bins=720, min_step=0.3, max_expansions=1e9,
                         bidirectional=False)
    assert time.monotonic() - t0 < 5.0
    assert mhs.parking.plan(str(data / "tpcap/Case1.csv")).status == "solved"


def test_ctrl_c_stops_a_raced_arm_plan(data):
    # arm139_6 runs until its limit (tests/data/generated_arms/SOURCE.md), on two threads: the
    # setting asked for and its raced partner. Both must stop.
    interrupt_after(0.3)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        mhs.arm.plan(str(data / "generated_arms/arm139_6.cfg"), time_limit=600)
    assert time.monotonic() - t0 < 5.0
    assert mhs.arm.plan(str(data / "sbpl/robarm/env1_6d.cfg")).status == "solved"


def test_ctrl_c_stops_a_plan_inside_a_python_heuristic(data):
    def slow(x, y, theta):
        time.sleep(0.05)  # hundreds of calls: the plan would take many seconds
        return 0.0

    interrupt_after(0.3)
    with pytest.raises(KeyboardInterrupt):
        mhs.parking.plan(str(data / "tpcap/Case2.csv"), heuristics=[slow], time_limit=600)


def test_two_threads_plan_at_once(data):
    """With the GIL held, the second plan could start only when the first ended; released,
    the two run side by side, so their intervals overlap almost wholly."""
    case = str(data / "tpcap/Case7.csv")
    spans = {}

    def run(i):
        t0 = time.monotonic()
        # A fine lattice of short primitives: each plan runs until its time limit.
        mhs.parking.plan(case, planner="hybrid-astar", time_limit=0.5, xy_resolution=0.05,
                         heading_bins=720, min_step=0.3, max_expansions=1e9, bidirectional=False)
        spans[i] = (t0, time.monotonic())

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = spans[0], spans[1]
    overlap = min(a1, b1) - max(a0, b0)
    assert overlap > 0.5 * min(a1 - a0, b1 - b0)


def test_input_error_names_the_file(data, tmp_path):
    assert issubclass(mhs.InputError, ValueError)
    bad = tmp_path / "bad.csv"
    bad.write_text("1,2,3\n")
    with pytest.raises(mhs.InputError, match="bad.csv"):
        mhs.parking.plan(bad)
    with pytest.raises(mhs.InputError, match="missing.csv"):
        mhs.parking.plan(tmp_path / "missing.csv")
    m = tmp_path / "bad.map"
    m.write_text("type octile\nheight 2\nwidth 2\nmap\n..\n.X\n")
    with pytest.raises(mhs.InputError, match=r"bad.map: line 6"):
        mhs.grid.load_map(str(m))
    v = tmp_path / "car.json"
    v.write_text('{"wheelbase": 2.8}')
    with pytest.raises(mhs.InputError, match="car.json"):
        mhs.parking.plan(data / "tpcap/Case1.csv", vehicle=str(v))
    with pytest.raises(mhs.InputError, match="robarm"):
        mhs.arm.plan(str(tmp_path / "robarm.cfg"))


@pytest.mark.parametrize("call,message", [
    (lambda d: mhs.parking.plan(d / "tpcap/Case1.csv", w1=0.5), r"w1: 0.5 is out of range"),
    (lambda d: mhs.parking.plan(d / "tpcap/Case1.csv", heading_bins=72.5), "not a whole number"),
    (lambda d: mhs.parking.plan(d / "tpcap/Case1.csv", wl=2), "unknown setting 'wl'"),
    (lambda d: mhs.parking.plan(d / "tpcap/Case1.csv", planner="rrt"), "planner: 'rrt'"),
    (lambda d: mhs.parking.plan(d / "tpcap/Case1.csv", planner="hybrid-astar",
                                heuristics=[lambda x, y, t: 0]), "smha or imha"),
    (lambda d: mhs.parking.plan(d / "tpcap/Case1.csv", heuristics=[3]), "not callable"),
    (lambda d: mhs.parking.plan(d / "tpcap/Case1.csv", heuristics=[lambda x, y, t: math.nan]),
     "returned nan"),
    (lambda d: mhs.search(0, lambda n: [(n + 1, -1.0)], lambda n: False, lambda n: 0),
     "is not finite and >= 0"),
    (lambda d: mhs.search(0, lambda n: [n + 1], lambda n: False, lambda n: 0),
     r"expected \(next_state, cost\) pairs"),
    (lambda d: mhs.search(0, lambda n: [], lambda n: False, lambda n: 0, planner="smha"),
     "at least one inadmissible heuristic"),
    (lambda d: mhs.grid.solve(mhs.grid.parse_map("type octile\nheight 1\nwidth 1\nmap\n.\n"), [],
                              planner="dijkstra"), "planner: 'dijkstra'"),
    (lambda d: mhs.parking.lot(slots=0), "slots: 0 is out of range"),
])
def test_bad_arguments_raise_input_error(data, call, message):
    with pytest.raises(mhs.InputError, match=message):
        call(data)
