"""The package's exceptions, all under one root, :class:`YumiPinError`.

Each also has the built-in base a caller would catch without knowing the package: bad input is
an :class:`InputError` (a ``ValueError``), a missing optional dependency a :class:`MissingExtraError`
(an ``ImportError``), a name not found an :class:`UnknownNameError` (a ``KeyError``), an external
tool that failed a :class:`ToolError` (a ``RuntimeError``). ``except yumi_pin.YumiPinError`` catches
every one of them.
"""

from __future__ import annotations

__all__ = [
    "AlgorithmicSingularityError",
    "ArmAngleError",
    "ArmMismatchError",
    "InputError",
    "MissingExtraError",
    "RepresentationSingularityError",
    "ToolError",
    "UnknownFrameError",
    "UnknownNameError",
    "YumiPinError",
    "require",
]


class YumiPinError(Exception):
    """The root of yumi-pin's errors."""


class InputError(YumiPinError, ValueError):
    """An argument or input the package cannot take; the message names it (and the line, for a file)."""


class UnknownNameError(YumiPinError, KeyError):
    """A name (a case, a scene item) that is not there."""


class ToolError(YumiPinError, RuntimeError):
    """An external tool the package drives (Chromium, a meshcat server) failed; the message says how."""


class MissingExtraError(YumiPinError, ImportError):
    """An optional tool is not installed; the message is one line naming the extra that installs
    it (``pip install 'yumi-pin[mujoco]'``)."""

    def __init__(self, what: str, module: str, extra: str) -> None:
        super().__init__(f"{what} needs {module}, not installed here: pip install 'yumi-pin[{extra}]'")
        self.name = module  # ImportError's: the missing module (a distribution name for Pillow)
        self.extra = extra


def require(module: str, extra: str, what: str):
    """``import module`` for ``what``, or :class:`MissingExtraError` naming ``extra``."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise MissingExtraError(what, module, extra) from None


class UnknownFrameError(InputError):
    """A frame name the arm does not have; the message lists the ones it has."""


class ArmMismatchError(InputError):
    """A :class:`yumi_pin.State` was passed with an ``arm=`` that is not the state's arm."""


class ArmAngleError(InputError):
    """The arm angle (or its rate) is not defined, or cannot be changed, at this pose."""


class RepresentationSingularityError(ArmAngleError):
    """The arm angle is undefined at this pose (representation singularity).

    ``measure`` is :func:`yumi_pin.redundancy.representation_measure` at the pose, ``reason`` says which lines
    line up.
    """

    def __init__(self, message: str, measure: float, reason: str) -> None:
        super().__init__(message)
        self.measure = measure
        self.reason = reason


class AlgorithmicSingularityError(ArmAngleError):
    """The arm angle cannot be changed with tool0 held: the self-motion leaves it unchanged."""
