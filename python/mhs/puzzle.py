"""Sliding-tile puzzles: Korf's instances and bare boards (the solver of `mhs puzzle`)."""

from ._mhs.puzzle import Instance, load, parse, solve

__all__ = ["Instance", "load", "parse", "solve"]
