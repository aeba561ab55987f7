import os
from typing import Any, Callable, Sequence

import numpy as np
import numpy.typing as npt

SETTINGS: list[dict[str, Any]]

class Scenario:
    name: str
    @staticmethod
    def load(path: str) -> Scenario: ...
    @staticmethod
    def parse(text: str, name: str = "<text>") -> Scenario: ...
    @property
    def start(self) -> tuple[float, float, float]: ...
    @property
    def goal(self) -> tuple[float, float, float]: ...
    @property
    def obstacles(self) -> list[npt.NDArray[np.float64]]: ...

class Vehicle:
    def __init__(self, wheelbase: float, front_overhang: float, rear_overhang: float,
                 width: float, max_steer: float) -> None: ...
    @staticmethod
    def load(name_or_path: str) -> Vehicle: ...
    wheelbase: float
    front_overhang: float
    rear_overhang: float
    width: float
    max_steer: float
    min_turning_radius: float
    def footprint(self, x: float, y: float, theta: float) -> npt.NDArray[np.float64]: ...

class Plan:
    status: str
    error: str
    stopped_by: str
    proof: str
    path: npt.NDArray[np.float64]
    kpis: dict[str, Any]
    expanded: npt.NDArray[np.float64]
    solutions: list[dict[str, float]]
    telemetry: dict[str, Any] | None
    planner: str
    case: str
    vehicle: Vehicle
    scenario: Scenario
    def to_json(self) -> str: ...
    def to_svg(self, show_expanded: bool = False) -> str: ...

class LotCase:
    name: str
    layout: str
    use: str
    slot: int
    row: str
    around_island: bool
    csv: str
    scenario: Scenario

def load(path: str | os.PathLike[str]) -> Scenario: ...
def plan(
    case: str | os.PathLike[str] | Scenario,
    *,
    vehicle: str | os.PathLike[str] | Vehicle = "tpcap",
    planner: str = "smha",
    heuristics: Sequence[Callable[[float, float, float], float]] = ...,
    record_expansions: bool = False,
    telemetry: bool = False,
    bidirectional: bool | None = None,
    shortcut: bool = ...,
    anytime: bool = ...,
    w1: float = ...,
    w2: float = ...,
    hybrid_weight: float = ...,
    time_limit: float = ...,
    max_expansions: float = ...,
    max_memory: float = ...,
    margin: float = ...,
    reverse_factor: float = ...,
    switch_penalty: float = ...,
    xy_resolution: float = ...,
    heading_bins: int = ...,
    steering_angles: int = ...,
    min_step: float = ...,
    max_step: float = ...,
) -> Plan: ...
def lot(*, layout: str = "parallel", slots: int = 28, aisle: float = 0.0,
        vehicle: str | Vehicle = "tpcap") -> list[LotCase]: ...
def sweep(
    cases: str | os.PathLike[str] | Sequence[str | os.PathLike[str] | Scenario],
    *,
    planners: Sequence[str] = ...,
    jobs: int = 1,
    vehicle: str | Vehicle = "tpcap",
    **settings: float | bool,
) -> list[dict[str, Any]]: ...
