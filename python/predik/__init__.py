"""predik: predictive inverse kinematics.

The compiled module ``predik._predik`` binds the C++ library; this package
re-exports it. See docs/python.md for the API.
"""

from ._predik import (  # noqa: F401
    PredictiveIK,
    Robot,
    StepResult,
    Task,
    kMaxDerivativeOrder,
    retarget,
    solve_qp,
)

__all__ = ["PredictiveIK", "Robot", "StepResult", "Task", "retarget", "solve_qp"]
