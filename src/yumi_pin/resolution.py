"""What a computed figure can resolve: below its floor a figure is rounding, and it is reported as 0.

An exactly singular pose has a smallest singular value of about 1e-17 of the largest, and its
distance to itself comes out about 1e-16 rad; a coordinate that is exactly 0 there comes out
+-1e-16. Those digits are the last bits of the arithmetic, and they differ from one machine (one
BLAS kernel) to another: the same wheel printed ``2.1e-17`` on one CPU and ``3.6e-17`` on another
for the same pose. So the functions that return such figures pass them through :func:`resolved`
with the floor that says what the computation resolves (:data:`yumi_pin.tolerances.RATIO_FLOOR`,
:data:`yumi_pin.tolerances.DISTANCE_FLOOR`), and a figure below it is exactly 0.0, the same on every
machine, in the API, the JSON and the text.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["resolved"]


def resolved(value: ArrayLike, floor: float) -> float | np.ndarray:
    """``value`` with every entry smaller than ``floor`` in size set to 0.0 (a float for a scalar,
    a new float array otherwise). NaN stays NaN."""
    out = np.array(value, dtype=float)
    out[np.abs(out) < floor] = 0.0
    return float(out) if out.ndim == 0 else out
