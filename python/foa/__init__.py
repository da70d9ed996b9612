"""foa: assigning disjoint sensor pairs to targets (focus of attention).

The C++ library behind ``import foa``: instances from numpy arrays or
scenes, every registered assigner and metric, metrics written in Python,
the filters and the per-step planner. docs/python.md has the whole API.

    import numpy as np
    import foa

    candidates = foa.Candidates(np.array([0, 1]), np.array([1, 2]), np.array([0, 0]),
                                np.array([0.5, 0.7]), num_sensors=3, num_targets=1)
    answer = foa.solve(candidates, "2-local")
    print(answer.tracks, answer.total_error)
"""

import sys as _sys

from . import _foa
from ._foa import (BEARING, RANGE, Assignment, AttentionPlanner, Candidates, PlanSummary,
                   Scene, SceneInstance, TargetBelief, assigners, load_instance, load_plugin,
                   metrics, register_metric, solve)

filters = _foa.filters
_sys.modules[__name__ + ".filters"] = filters

__all__ = ["BEARING", "RANGE", "Assignment", "AttentionPlanner", "Candidates", "PlanSummary",
           "Scene", "SceneInstance", "TargetBelief", "assigners", "filters", "load_instance",
           "load_plugin", "metrics", "register_metric", "solve"]
