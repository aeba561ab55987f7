"""Planar arms with any number of links, from SBPL robarm files (the planner of `mhs arm`)."""

from ._mhs.arm import Plan, plan

__all__ = ["Plan", "plan"]
