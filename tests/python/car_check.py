"""An independent check of a parking path, written apart from the planner: the car's exact
rectangle at every sample must not meet any obstacle polygon (edges crossing, or one inside the
other), consecutive samples must be close, and the path must end at the goal."""

import math


def rectangle(vehicle, x, y, theta):
    c, s = math.cos(theta), math.sin(theta)
    front, rear, half = vehicle.wheelbase + vehicle.front_overhang, -vehicle.rear_overhang, vehicle.width / 2
    return [(x + c * a - s * b, y + s * a + c * b)
            for a, b in ((front, half), (rear, half), (rear, -half), (front, -half))]


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _segments_meet(p1, p2, q1, q2):
    d1, d2 = _cross(q1, q2, p1), _cross(q1, q2, p2)
    d3, d4 = _cross(p1, p2, q1), _cross(p1, p2, q2)
    return d1 * d2 < 0 and d3 * d4 < 0


def _inside(pt, poly):
    x, y = pt
    inside = False
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % len(poly)]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def polygons_meet(a, b):
    for i in range(len(a)):
        for j in range(len(b)):
            if _segments_meet(a[i], a[(i + 1) % len(a)], b[j], b[(j + 1) % len(b)]):
                return True
    return _inside(a[0], b) or _inside(b[0], a)


def problems(plan, scenario, max_gap=0.15, goal_tol=1e-3):
    """Every problem found with a solved plan's path (empty: the path is good)."""
    out = []
    obstacles = [[tuple(v) for v in poly] for poly in scenario.obstacles]
    path = plan.path
    for k, (x, y, theta, _) in enumerate(path):
        rect = rectangle(plan.vehicle, x, y, theta)
        for n, poly in enumerate(obstacles):
            if polygons_meet(rect, poly):
                out.append(f"sample {k} meets obstacle {n + 1}")
        if k and math.hypot(x - path[k - 1][0], y - path[k - 1][1]) > max_gap:
            out.append(f"samples {k - 1} and {k} are far apart")
    gx, gy, gt = scenario.goal
    x, y, theta = path[-1][:3]
    if math.hypot(x - gx, y - gy) > goal_tol or abs(math.remainder(theta - gt, 2 * math.pi)) > goal_tol:
        out.append("the path does not end at the goal")
    return out
