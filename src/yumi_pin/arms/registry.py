"""The built-in arms by name, and the one function that turns an ``arm=`` argument into an Arm."""

from __future__ import annotations

from collections.abc import Mapping

from yumi_pin.arms.arm import Arm
from yumi_pin.arms.iiwa import IIWA
from yumi_pin.arms.yumi import YUMI
from yumi_pin.errors import InputError
from yumi_pin.immutable import ReadOnlyMapping

__all__ = ["ARMS", "resolve"]

#: The built-in arms by name (read-only).
ARMS: Mapping[str, Arm] = ReadOnlyMapping({YUMI.name: YUMI, IIWA.name: IIWA})


def resolve(arm: Arm | str | None) -> Arm:
    """``arm`` itself, a built-in arm by name (``"yumi"``), or YuMi for None: the default of every
    function that takes ``arm=``. ``ValueError`` for anything else."""
    if arm is None:
        return YUMI
    if isinstance(arm, Arm):
        return arm
    if isinstance(arm, str) and arm in ARMS:
        return ARMS[arm]
    raise InputError(f"arm must be an Arm or one of {', '.join(ARMS)}, got {arm!r}")
