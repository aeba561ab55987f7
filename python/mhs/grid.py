"""MovingAI grid maps and scenarios (the solver of `mhs grid`)."""

from ._mhs.grid import GridMap, GridScenario, load_map, load_scen, parse_map, solve

__all__ = ["GridMap", "GridScenario", "load_map", "load_scen", "parse_map", "solve"]
