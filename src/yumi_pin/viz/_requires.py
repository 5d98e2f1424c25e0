"""What :mod:`yumi_pin.viz` needs beyond yumi-pin itself: meshcat and Pillow, the ``yumi-pin[viz]``
extra. Imported first by ``yumi_pin.viz``, so that a missing one is an ImportError saying what to
install, not a traceback from deep inside a drawing module."""

from __future__ import annotations

import importlib
import warnings

from yumi_pin.errors import MissingExtraError

#: (module, distribution) of each package the drawing modules import.
NEEDS: tuple[tuple[str, str], ...] = (("meshcat", "meshcat"), ("PIL", "Pillow"))

for _module, _ in NEEDS:
    try:
        with warnings.catch_warnings():  # pyzmq's DeprecationWarning on meshcat's import (meshcat 0.3.2)
            warnings.simplefilter("ignore", DeprecationWarning)
            importlib.import_module(_module)
    except ImportError as _exc:  # the module itself, or one it needs (meshcat needs Pillow too)
        _missing = (_exc.name or _module).split(".")[0]
        _dist = dict(NEEDS).get(_missing, _missing)
        raise MissingExtraError("yumi_pin.viz", _dist, "viz") from _exc
