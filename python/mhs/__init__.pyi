from typing import Any, Callable, Hashable, Iterable, Sequence

from . import arm as arm, grid as grid, lattice as lattice, parking as parking, puzzle as puzzle

__version__: str

class InputError(ValueError):
    """Bad input: a malformed file or a bad argument, with the CLI's one-line message."""

class SearchResult:
    status: str
    stopped_by: str
    path: list[Any]
    cost: float
    bound: float
    expansions: int
    expansions_per_queue: list[int]
    generated: int
    iterations: int
    nodes: int
    solutions: list[dict[str, float]]
    time_ms: float
    solved: bool

def search(
    start: Hashable,
    successors: Callable[[Any], Iterable[tuple[Any, float]]],
    is_goal: Callable[[Any], bool],
    anchor: Callable[[Any], float],
    heuristics: Sequence[Callable[[Any], float]] = ...,
    planner: str = "astar",
    w1: float = 1.0,
    w2: float = 1.0,
    time_limit: float | None = None,
    max_expansions: int | None = None,
    max_memory: float = 4.0,
    anytime: bool = False,
    schedule: str = "round-robin",
) -> SearchResult: ...
