from typing import Any, Sequence

class Instance:
    def __init__(self, tiles: Sequence[int], id: int = 1) -> None: ...
    id: int
    optimal: int
    ida_nodes: int
    n: int
    tiles: list[int]
    line: int

def load(path: str) -> list[Instance]: ...
def parse(text: str, name: str = "<text>") -> list[Instance]: ...
def solve(
    instances: Sequence[Instance],
    *,
    planner: str = "astar",
    w1: float = 1.0,
    w2: float = 1.0,
    time_limit: float | None = 10.0,
    max_expansions: int | None = None,
    max_memory: float = 4.0,
    anytime: bool = False,
    schedule: str = "round-robin",
) -> list[dict[str, Any]]: ...
