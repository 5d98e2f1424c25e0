"""The package's exceptions. Each is a ``ValueError``, so code that caught ``ValueError`` still does,
except :class:`MissingExtraError`, an ``ImportError``."""

from __future__ import annotations

__all__ = [
    "AlgorithmicSingularityError",
    "ArmAngleError",
    "ArmMismatchError",
    "MissingExtraError",
    "RepresentationSingularityError",
    "UnknownFrameError",
    "YumiPinError",
    "require",
]


class YumiPinError(ValueError):
    """Base of yumi-pin's errors."""


class MissingExtraError(ImportError):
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


class UnknownFrameError(YumiPinError):
    """A frame name the arm does not have; the message lists the ones it has."""


class ArmMismatchError(YumiPinError):
    """A :class:`yumi_pin.State` was passed with an ``arm=`` that is not the state's arm."""


class ArmAngleError(YumiPinError):
    """The arm angle (or its rate) is not defined, or cannot be changed, at this pose."""


class RepresentationSingularityError(ArmAngleError):
    """The arm angle is undefined at this pose (representation singularity).

    ``measure`` is :func:`yumi_pin.representation_measure` at the pose, ``reason`` says which lines
    line up.
    """

    def __init__(self, message: str, measure: float, reason: str) -> None:
        super().__init__(message)
        self.measure = measure
        self.reason = reason


class AlgorithmicSingularityError(ArmAngleError):
    """The arm angle cannot be changed with tool0 held: the self-motion leaves it unchanged."""
