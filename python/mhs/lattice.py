"""Mobile robots on an (x, y, heading) lattice of motion primitives (the planner of `mhs lattice`)."""

from ._mhs.lattice import Plan, plan

__all__ = ["Plan", "plan"]
