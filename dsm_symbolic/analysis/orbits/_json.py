"""JSON helpers: plain Python types, sorted keys, no NaN (a NaN is a bug, reported loudly)."""

from __future__ import annotations

import json
import math

import numpy as np

from ...errors import NumericError


def clean(obj, path="$"):
    """Recursively convert NumPy scalars/arrays to Python types; reject NaN and infinity."""
    if isinstance(obj, dict):
        return {str(k): clean(v, f"{path}.{k}") for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [clean(v, f"{path}[{i}]") for i, v in enumerate(obj)]
    if isinstance(obj, np.ndarray):
        return clean(obj.tolist(), path)
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        v = float(obj)
        if not math.isfinite(v):
            raise NumericError(f"non-finite number at {path}: {v!r}")
        return v
    if isinstance(obj, (complex, np.complexfloating)):
        return {"re": clean(obj.real, path + ".re"), "im": clean(obj.imag, path + ".im")}
    return obj


def dumps(obj) -> str:
    return json.dumps(clean(obj), sort_keys=True, indent=2, allow_nan=False)
