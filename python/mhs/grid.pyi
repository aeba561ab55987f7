from typing import Any, Sequence

import numpy as np
import numpy.typing as npt

class GridMap:
    width: int
    height: int
    passable: npt.NDArray[np.uint8]
    def free(self, x: int, y: int) -> bool: ...

class GridScenario:
    bucket: int
    map: str
    start: tuple[int, int]
    goal: tuple[int, int]
    optimal: float
    line: int

def load_map(path: str) -> GridMap: ...
def parse_map(text: str, name: str = "<text>") -> GridMap: ...
def load_scen(path: str, map: GridMap | None = None) -> list[GridScenario]: ...
def solve(
    map: GridMap,
    scenarios: Sequence[GridScenario],
    *,
    planner: str = "astar",
    w1: float = 1.0,
    w2: float = 1.0,
    time_limit: float | None = 10.0,
    max_expansions: int | None = None,
    max_memory: float = 4.0,
    pivots: int = 4,
    anytime: bool = False,
    schedule: str = "round-robin",
) -> list[dict[str, Any]]: ...
