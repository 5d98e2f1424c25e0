"""Every error the package raises is a YumiPinError, with the built-in base a caller would catch
(yumi_pin.errors)."""

from __future__ import annotations

import ast
import builtins
import importlib
import inspect
import pkgutil

import numpy as np
import pytest

import yumi_pin
from conftest import REPO
from yumi_pin.errors import InputError, MissingExtraError, ToolError, UnknownNameError, YumiPinError

SRC = REPO / "src" / "yumi_pin"
BUILTIN_ERRORS = {
    n
    for n in dir(builtins)
    if isinstance(getattr(builtins, n), type) and issubclass(getattr(builtins, n), BaseException)
}
#: What Python asks for by name: a module's ``__getattr__`` raises AttributeError, ``__main__`` SystemExit.
PROTOCOL = {"AttributeError", "NotImplementedError", "StopIteration", "SystemExit"}


def _modules():
    for info in pkgutil.walk_packages([str(SRC)], "yumi_pin."):
        if info.name.endswith(("__main__", ".compiled")):
            continue
        yield importlib.import_module(info.name)


def test_every_exception_class_of_the_package_is_a_yumi_pin_error():
    found = []
    for module in _modules():
        for _, cls in inspect.getmembers(module, inspect.isclass):
            if (
                issubclass(cls, BaseException)
                and cls.__module__.startswith("yumi_pin")
                and not cls.__name__.startswith("_")
            ):
                found.append(cls)
                assert issubclass(cls, YumiPinError), cls
    assert len(found) >= 10


def test_the_library_raises_only_its_own_errors():
    # the command line raises UsageError (a YumiPinError); the library raises nothing built-in directly
    for path in SRC.rglob("*.py"):
        if "cli" in path.parts:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (
                isinstance(node, ast.Raise)
                and isinstance(node.exc, ast.Call)
                and isinstance(node.exc.func, ast.Name)
            ):
                name = node.exc.func.id
                assert name not in BUILTIN_ERRORS - PROTOCOL, (
                    f"{path.relative_to(SRC)}:{node.lineno} raises {name}"
                )


def test_the_built_in_bases_still_catch_them():
    assert issubclass(InputError, ValueError) and issubclass(MissingExtraError, ImportError)
    assert issubclass(UnknownNameError, KeyError) and issubclass(ToolError, RuntimeError)
    with pytest.raises(ValueError, match="tol must be a non-negative number") as caught:
        yumi_pin.classify(np.zeros(7), tol=-1.0)
    assert isinstance(caught.value, YumiPinError)
    with pytest.raises(YumiPinError):
        yumi_pin.YUMI.cases.get("no such case")
    from yumi_pin.arms.urdf_import import URDFImportError
    from yumi_pin.inverse.rapid import RapidError

    assert issubclass(URDFImportError, InputError) and issubclass(RapidError, InputError)
