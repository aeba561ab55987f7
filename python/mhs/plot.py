"""Pictures of plans with matplotlib (imported only when this module is).

    import mhs, mhs.plot
    p = mhs.parking.plan("Case1.csv")
    ax = mhs.plot.plan(p)
    ax.figure.savefig("case1.png")
"""

import math

import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection
from matplotlib.patches import Polygon

from . import lattice as _lattice
from . import parking as _parking

__all__ = ["plan"]

FORWARD, REVERSE = "#2277cc", "#dd3333"


def plan(p, ax=None, footprint_every=1.0, show_expanded=False):
    """Draws a plan on `ax` (a new figure's axes when None) and returns the axes.

    A parking plan shows the obstacles, the start (green) and goal (red) footprints, the path in
    two colours (forward, reverse) with the car's footprint about every `footprint_every` metres,
    and the expanded poses when planned with record_expansions=True and show_expanded is set. A
    lattice plan shows its path.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 8))
    if isinstance(p, _parking.Plan):
        _parking_plan(p, ax, footprint_every, show_expanded)
    elif isinstance(p, _lattice.Plan):
        path = p.path
        if len(path):
            ax.plot(path[:, 0], path[:, 1], color=FORWARD, lw=1.5)
            ax.plot(*path[0, :2], "o", color="#22aa77")
            ax.plot(*path[-1, :2], "o", color="#cc2222")
        ax.set_title(f"{p.status}, cost {p.cost:g}, {p.path_length_m:.2f} m")
    else:
        raise TypeError(f"mhs.plot.plan draws parking and lattice plans, not {type(p).__name__}")
    ax.set_aspect("equal")
    return ax


def _parking_plan(p, ax, every, show_expanded):
    s, car = p.scenario, p.vehicle
    for poly in s.obstacles:
        ax.add_patch(Polygon(poly, closed=True, facecolor="#888888", edgecolor="#333333"))
    if show_expanded and len(p.expanded):
        ax.plot(p.expanded[:, 0], p.expanded[:, 1], ".", color="#f0a030", ms=2, alpha=0.5)
    for pose, colour in ((s.start, "#22aa77"), (s.goal, "#cc2222")):
        ax.add_patch(Polygon(car.footprint(*pose), closed=True, fill=False, edgecolor=colour, lw=2))
    path = p.path
    if len(path) > 1:
        segments = [[path[i - 1, :2], path[i, :2]] for i in range(1, len(path))]
        colours = [REVERSE if d < 0 else FORWARD for d in path[1:, 3]]
        ax.add_collection(LineCollection(segments, colors=colours, linewidths=2))
        since = math.inf
        for i in range(1, len(path)):
            since += math.hypot(*(path[i, :2] - path[i - 1, :2]))
            if since >= every:
                ax.add_patch(Polygon(car.footprint(*path[i, :3]), closed=True, fill=False,
                                     edgecolor=colours[i - 1], lw=0.5, alpha=0.6))
                since = 0.0
    xs = [v[0] for poly in s.obstacles for v in poly] + [s.start[0], s.goal[0]]
    ys = [v[1] for poly in s.obstacles for v in poly] + [s.start[1], s.goal[1]]
    ax.set_xlim(min(xs) - 3, max(xs) + 3)
    ax.set_ylim(min(ys) - 3, max(ys) + 3)
    k = p.kpis
    ax.set_title(f"{p.case}: {p.status} with {p.planner}, {k['path_length_m']:.2f} m, "
                 f"{k['direction_changes']} direction changes, {k['time_ms']:.0f} ms", fontsize=9)
