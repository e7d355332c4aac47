"""eigenhand: quasistatic grasp analysis and design optimization of underactuated hands.

The C++ library's entry points with NumPy arrays in and out (docs/python.md).
Bad input raises eigenhand.InputError (a ValueError) whose text is the CLI's
``FILE:LINE: reason``; solver outcomes are statuses in the results.
"""

import json
import os
import tempfile

from ._eigenhand import (
    AnalysisResult,
    CandidatesResult,
    Closing,
    Design,
    InputError,
    MjcfExport,
    OptimizeResult,
    PlanResult,
    Pool,
    QualityResult,
    SoftFingerResult,
    StiffnessResult,
    SweepResult,
    analyze,
    candidates,
    export_mjcf,
    load_design,
    load_pool,
    plan,
    quality,
    simulate,
    soft_finger,
    stiffness,
    sweep,
)
from . import _eigenhand

__all__ = [
    "AnalysisResult",
    "CandidatesResult",
    "Closing",
    "Design",
    "InputError",
    "MjcfExport",
    "OptimizeResult",
    "PlanResult",
    "Pool",
    "QualityResult",
    "SoftFingerResult",
    "StiffnessResult",
    "SweepResult",
    "analyze",
    "candidates",
    "export_mjcf",
    "load_design",
    "load_pool",
    "optimize",
    "plan",
    "quality",
    "simulate",
    "soft_finger",
    "stiffness",
    "sweep",
]

# Keys of an optimize spec that hold paths (relative to the spec's folder).
_SPEC_PATHS = ("design", "pool", "output")


def _absolute_spec(spec, base_dir):
    """A copy of a spec dict with its paths made absolute against base_dir."""
    out = dict(spec)
    out.setdefault("format", "eigenhand-optimize/1")
    out.setdefault("output", "optimize-output")
    for key in _SPEC_PATHS:
        if key in out:
            out[key] = os.path.join(base_dir, os.fspath(out[key]))
    if "pools" in out:
        pools = []
        for entry in out["pools"]:
            if isinstance(entry, dict):
                entry = dict(entry)
                entry["pool"] = os.path.join(base_dir, os.fspath(entry["pool"]))
            else:
                entry = os.path.join(base_dir, os.fspath(entry))
            pools.append(entry)
        out["pools"] = pools
    return out


def optimize(spec, *, threads=None, backend=None, objective=None, transpose=None, strict=None,
             geometry_check=None, package_path=(), base_dir=None):
    """The global design QP over a pool (thesis §6.4.2), as ``eigenhand optimize`` runs it, without writing files.

    spec: an eigenhand-optimize/1 file (str or os.PathLike), or the same as a dict, whose paths are taken
    relative to base_dir (default: the working folder). threads: None or 0 = every core. backend: ipm | ipopt;
    objective: squares | norms | reweighted; transpose, strict, geometry_check: override the spec's.
    Returns an OptimizeResult; a solver that does not reach an optimum is its status, not an exception.
    """
    kwargs = dict(threads=threads, backend=backend, objective=objective, transpose=transpose, strict=strict,
                  geometry_check=geometry_check, package_path=list(package_path))
    if not isinstance(spec, dict):
        return _eigenhand._optimize(spec, **kwargs)
    data = _absolute_spec(spec, os.path.abspath(base_dir if base_dir is not None else os.getcwd()))
    with tempfile.TemporaryDirectory(prefix="eigenhand-spec-") as folder:
        path = os.path.join(folder, "spec.json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=2)  # one key per line: an error's line names its key
        return _eigenhand._optimize(path, **kwargs)
