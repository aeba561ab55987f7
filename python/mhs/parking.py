"""Automated parking: TPCAP cases, cars, plans, lots and sweeps (the C++ planner of `mhs plan`)."""

from ._mhs.parking import SETTINGS, LotCase, Plan, Scenario, Vehicle, lot, plan, sweep

__all__ = ["SETTINGS", "LotCase", "Plan", "Scenario", "Vehicle", "load", "lot", "plan", "sweep"]


def load(path):
    """Reads a TPCAP case CSV into a Scenario (mhs.InputError names the file on bad input)."""
    return Scenario.load(str(path))
