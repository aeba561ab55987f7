from typing import Any

import numpy as np
import numpy.typing as npt

class Plan:
    status: str
    error: str
    stopped_by: str
    proof: str
    cost: float
    bound: float
    solutions: list[dict[str, Any]]
    race: dict[str, Any] | None
    trees: dict[str, Any] | None
    telemetry: dict[str, Any] | None
    path: npt.NDArray[np.float64]
    links: list[float]
    expanded_states: int
    time_ms: float
    kpis: dict[str, Any]
    def to_json(self) -> str: ...
    def to_svg(self) -> str: ...

def plan(
    env: str,
    *,
    planner: str = "smha",
    w1: float = 5.0,
    w2: float = 1.5,
    time_limit: float | None = 10.0,
    max_expansions: int | None = None,
    max_memory: float = 4.0,
    anytime: bool = False,
    schedule: str = "round-robin",
    telemetry: bool = False,
) -> Plan: ...
