"""The one JSON writer of the command line: strict JSON, always.

Python's ``json.dumps`` writes ``NaN`` and ``Infinity`` for non-finite floats, which JSON parsers
reject. Here such a value is written as ``null``, and the object it sits in at the top gets a
``null_reasons`` entry naming the field (a dotted path, list items by index) and why: a value that
cannot be computed is ``null`` with a reason. numpy scalars and arrays are written as numbers and
lists.
"""

from __future__ import annotations

import json
import math

import numpy as np

__all__ = ["dumps", "strict"]


def strict(value: object, reasons: dict[str, str] | None = None, path: str = "") -> object:
    """``value`` with every non-finite float replaced by None (its dotted path and why in ``reasons``),
    numpy scalars and arrays turned into Python numbers and lists, tuples into lists."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    elif isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        if math.isfinite(value):
            return value
        if reasons is not None:
            reasons[path or "value"] = f"not a finite number ({value})"
        return None
    if isinstance(value, dict):
        return {k: strict(v, reasons, f"{path}.{k}" if path else str(k)) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [strict(v, reasons, f"{path}[{i}]") for i, v in enumerate(value)]
    return value


def dumps(report: object, indent: int | None = None) -> str:
    """``report`` as strict JSON (one line unless ``indent``): no ``NaN``/``Infinity``; a dict gets
    ``null_reasons`` when a value had to be written as ``null``."""
    reasons: dict[str, str] = {}
    out = strict(report, reasons)
    if reasons and isinstance(out, dict):
        out = {**out, "null_reasons": {**out.get("null_reasons", {}), **reasons}}
    return json.dumps(out, allow_nan=False, indent=indent)
