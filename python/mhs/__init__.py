"""mhs: multi-heuristic search for robot motion planning.

The C++ engine (A*, weighted A*, SMHA*, IMHA*, bidirectional search) and its domains, from Python:

    import mhs
    p = mhs.parking.plan("Case1.csv", planner="smha", bidirectional=True, time_limit=10.0)
    r = mhs.search(start, successors, is_goal, anchor, heuristics=[h1, h2], planner="smha")

Submodules: parking, grid, puzzle, lattice, arm, and plot (matplotlib, imported when used).
Bad files and arguments raise mhs.InputError, a subclass of ValueError.
"""

from ._mhs import InputError, SearchResult, search
from . import arm, grid, lattice, parking, puzzle

__all__ = ["InputError", "SearchResult", "search", "parking", "grid", "puzzle", "lattice", "arm",
           "plot"]
__version__ = "0.1.0"


def __getattr__(name):
    # mhs.plot needs matplotlib: it is imported only when it is used.
    if name == "plot":
        import importlib
        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'mhs' has no attribute {name!r}")
