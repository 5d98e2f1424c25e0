"""Checks of the file paths the API and the command line take: files to read and paths to write.

One validator per kind of path, so the Python API and the command line refuse a bad path with the
same message: :func:`input_file` (a file to read), :func:`output_file` (a file to write) and
:func:`output_folder` (a folder to write into, created if missing). Each returns the path as a
:class:`pathlib.Path` or raises :class:`ValueError` with one line naming the path and the problem.
:func:`npy_header` checks a ``.npy`` file to read: its header, against the file's size.

They check what can be known before opening: the name (a str or os.PathLike, not empty, no NUL
byte, each name in it at most the system's limit of 255 bytes, the whole under 4096), then the file
system (exists, a folder or a regular file, readable or writable). A file can still change between
the check and the opening; callers keep catching :class:`OSError` there.
"""

from __future__ import annotations

import errno
import importlib
import math
import os
import stat
import tokenize
import warnings
from pathlib import Path

import numpy as np

from yumi_pin.errors import InputError

__all__ = ["NAME_MAX", "PATH_MAX", "input_file", "npy_header", "output_file", "output_folder", "write_text"]

#: The longest name of one file or folder (bytes), and of a whole path, most file systems allow.
NAME_MAX: int = 255
PATH_MAX: int = 4096
_SHOWN = 120  # a longer path is shown shortened in a message
_SEPARATORS = tuple(s for s in (os.sep, os.altsep) if s)
#: What numpy's .npy header readers raise on a malformed header (they mostly say ValueError; the
#: tokenizer numpy retries a header with, as one written by Python 2, its own error).
_HEADER_ERRORS = (
    ValueError,
    TypeError,
    KeyError,
    IndexError,
    SyntaxError,
    RecursionError,
    OverflowError,
    tokenize.TokenError,
)
_KINDS = (
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a FIFO"),
    (stat.S_ISSOCK, "a socket"),
)


def _shown(text: str) -> str:
    """``text`` for a message: surrogates (undecodable bytes) escaped, shortened in the middle when
    long."""
    text = text.encode("utf-8", "backslashreplace").decode("utf-8")
    if len(text) <= _SHOWN:
        return text
    return f"{text[:60]}...{text[-40:]} ({len(text)} characters)"


def _kind(mode: int) -> str:
    """What a file that is neither a folder nor a regular file is."""
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def _text(path: object, what: str, prefix: str = "") -> str:
    """The path as a str, after the checks of its name alone: type, empty, NUL, encoding, length.
    ``prefix`` starts the messages that name the path ("cannot write ")."""
    if isinstance(path, bytes) or not isinstance(path, str | os.PathLike):
        raise InputError(f"the {what} path must be a str or os.PathLike, got {type(path).__name__}")
    text = os.fspath(path)
    if not isinstance(text, str):  # an os.PathLike of bytes
        raise InputError(f"the {what} path must be a str or os.PathLike of str, got {type(text).__name__}")
    if not text.strip():
        raise InputError(f"the {what} path is empty")
    shown = prefix + _shown(text)
    if "\x00" in text:
        raise InputError(f"{shown}: the path holds a NUL byte")
    try:
        raw = os.fsencode(text)
    except UnicodeError as exc:
        raise InputError(f"{shown}: the path cannot be encoded for the file system ({exc.reason})") from None
    parts = raw.replace(os.fsencode(os.altsep or os.sep), os.fsencode(os.sep)).split(os.fsencode(os.sep))
    longest = max(len(part) for part in parts)
    if longest > NAME_MAX:
        raise InputError(f"{shown}: a name in the path is {longest} bytes long, over the limit of {NAME_MAX}")
    if len(raw) >= PATH_MAX:
        raise InputError(f"{shown}: the path is {len(raw)} bytes long, over the limit of {PATH_MAX - 1}")
    return text


def _blocking_file(path: Path) -> Path | None:
    """The outermost folder in ``path`` that exists but is a file (so nothing can be below it)."""
    for parent in reversed(path.parents):
        try:
            if not stat.S_ISDIR(os.stat(parent).st_mode):
                return parent
        except (OSError, ValueError):
            return None
    return None


class _Unreachable(Exception):
    """``os.stat`` failed for a reason other than "nothing there": ``reason`` says which; ``missing``
    when a folder on the way is a file (so the path cannot exist)."""

    def __init__(self, reason: str, missing: bool = False) -> None:
        super().__init__(reason)
        self.reason, self.missing = reason, missing


def _stat(path: Path) -> os.stat_result | None:
    """``os.stat(path)``, or None if nothing is there; :class:`_Unreachable` if it cannot tell."""
    try:
        return os.stat(path)
    except FileNotFoundError:
        return None
    except NotADirectoryError:
        blocking = _blocking_file(path)
        if blocking is None:
            return None
        raise _Unreachable(f"{blocking} is a file, not a folder", missing=True) from None
    except PermissionError:
        raise _Unreachable("permission denied") from None
    except OSError as exc:
        if exc.errno == errno.ENAMETOOLONG:
            raise _Unreachable("the path or a name in it is too long for the system") from None
        raise _Unreachable(exc.strerror or str(exc)) from None


def input_file(path: str | os.PathLike[str], what: str = "file") -> Path:
    """``path``, checked as a file to read. Refused (ValueError naming the path and the problem): a
    path that is not a str or os.PathLike, is empty or blank, holds a NUL byte, has a name longer
    than :data:`NAME_MAX` bytes or is :data:`PATH_MAX` bytes or more; nothing there ("no such
    file", or which folder in it is a file, or a broken symbolic link); a folder; not a regular file
    (a device such as /dev/null, a FIFO, a socket); a file that cannot be read (permission).
    ``what`` names the path in the messages about its type and emptiness ("URDF file")."""
    text = _text(path, what)
    shown, target = _shown(text), Path(text)
    try:
        info = _stat(target)
    except _Unreachable as exc:
        problem = "no such file" if exc.missing else "cannot be read"
        raise InputError(f"{shown}: {problem} ({exc.reason})") from None
    if info is None:
        if os.path.lexists(target):
            raise InputError(f"{shown}: is a broken symbolic link (what it points to does not exist)")
        raise InputError(f"{shown}: no such file")
    if stat.S_ISDIR(info.st_mode):
        raise InputError(f"{shown}: is a folder, not a file")
    if not stat.S_ISREG(info.st_mode):
        raise InputError(f"{shown}: is not a regular file (it is {_kind(info.st_mode)})")
    if not os.access(target, os.R_OK):
        raise InputError(f"{shown}: cannot be read (permission denied)")
    return target


def _writable_folder(folder: Path, parents: bool, shown: str) -> None:
    """The folder a path is to be written in: it exists (or, with ``parents``, its nearest existing
    ancestor does), is a folder, and this process may create files in it."""
    for candidate in [folder, *folder.parents] if parents else [folder]:
        try:
            info = _stat(candidate)
        except _Unreachable as exc:
            raise InputError(f"{shown}: {exc.reason}") from None
        if info is None:
            continue
        if not stat.S_ISDIR(info.st_mode):
            raise InputError(f"{shown}: {candidate} is a file, not a folder")
        if not os.access(candidate, os.W_OK | os.X_OK):
            raise InputError(f"{shown}: folder {candidate} is not writable (permission denied)")
        return
    if not parents:
        raise InputError(f"{shown}: folder {folder} does not exist")


def output_file(path: str | os.PathLike[str], what: str = "output", *, parents: bool = False) -> Path:
    """``path``, checked as a file to write (it need not exist). Refused (ValueError naming the path
    and the problem): the name checks of :func:`input_file`; a name ending in a path separator (a
    folder's); an existing folder, or socket; an existing file that cannot be written; a folder on
    the way that is a file; the folder it goes in missing ("folder X does not exist"; with
    ``parents``, the caller creates missing folders, and the nearest existing one is checked) or
    not writable. Devices and FIFOs (/dev/null, /dev/stdout) are accepted. ``what`` names the path
    in the messages about its type and emptiness."""
    text = _text(path, what, "cannot write ")
    target = Path(text)
    shown = f"cannot write {_shown(text)}"
    try:
        info = _stat(target)
    except _Unreachable as exc:
        raise InputError(f"{shown}: {exc.reason}") from None
    if info is not None and stat.S_ISDIR(info.st_mode):
        raise InputError(f"{shown}: it is a folder")
    if text.endswith(_SEPARATORS):
        raise InputError(f"{shown}: the path ends in {text[-1]!r}, so it names a folder, not a file")
    if info is not None:
        if stat.S_ISSOCK(info.st_mode):
            raise InputError(f"{shown}: it is a socket")
        if not os.access(target, os.W_OK):
            raise InputError(f"{shown}: permission denied")
        return target
    _writable_folder(target.parent, parents, shown)
    return target


def write_text(
    path: str | os.PathLike[str], text: str, what: str = "output", *, parents: bool = False
) -> Path:
    """Write ``text`` (UTF-8) to ``path``, checked first by :func:`output_file` (with ``parents``, its
    missing folders are created); returns the path. ``ValueError`` naming the problem, for a bad
    path or for what only writing finds (a full disk, a file that changed since the check)."""
    target = output_file(path, what, parents=parents)
    try:
        if parents:
            target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot write {_shown(str(target))}: {exc.strerror or exc}") from None
    return target


def output_folder(path: str | os.PathLike[str], what: str = "output folder") -> Path:
    """``path``, checked as a folder to write files into: an existing folder, or one the caller
    creates (with its missing parents). Refused (ValueError naming the path and the problem): the
    name checks of :func:`input_file`; a path that exists and is not a folder (a file, a device);
    a folder on the way that is a file; a folder (or its nearest existing ancestor) not writable.
    ``what`` names the path in the messages about its type and emptiness."""
    text = _text(path, what, "cannot create ")
    target, shown = Path(text), _shown(text)
    try:
        info = _stat(target)
    except _Unreachable as exc:
        raise InputError(f"cannot create {shown}: {exc.reason}") from None
    if info is None:
        _writable_folder(target.parent, True, f"cannot create {shown}")
        return target
    if stat.S_ISREG(info.st_mode):
        raise InputError(f"{shown} is a file, not a folder")
    if not stat.S_ISDIR(info.st_mode):
        raise InputError(f"{shown} exists and is not a folder (it is {_kind(info.st_mode)})")
    if not os.access(target, os.W_OK | os.X_OK):
        raise InputError(f"cannot write into {shown}: permission denied")
    return target


def _brief(exc: BaseException) -> str:
    """An exception's message for one of ours: its first line, at most 160 characters."""
    text = (str(exc).splitlines() or [type(exc).__name__])[0]
    return text if len(text) <= 160 else text[:150] + " ..."


def _header_reader(version: tuple[int, int]):
    """numpy's reader of a .npy header of this format version, or None for a version it has none of."""
    fmt = np.lib.format
    if version in ((1, 0), (2, 0)):
        return fmt.read_array_header_1_0 if version == (1, 0) else fmt.read_array_header_2_0
    if version == (3, 0):  # UTF-8 field names; numpy reads it with the private twin of the 2.0 reader
        for module in ("numpy.lib._format_impl", "numpy.lib.format"):  # numpy 2, numpy 1
            read = getattr(importlib.import_module(module), "_read_array_header", None)
            if read is not None:
                return lambda fh: read(fh, version)
    return None


def _read_header(target: Path, bad: str) -> tuple[tuple[int, ...], np.dtype, int, int]:
    """A .npy file's header: shape, dtype, where the data starts, the file's size."""
    with target.open("rb") as fh:
        size = os.fstat(fh.fileno()).st_size
        if size == 0:
            raise InputError(f"{bad} (the file is empty)")
        if fh.read(4) == b"PK\x03\x04":
            raise InputError(f"{bad} (a zip archive, an .npz perhaps: save one array with numpy.save)")
        fh.seek(0)
        try:
            version = np.lib.format.read_magic(fh)
            read = _header_reader(version)
            if read is None:
                raise InputError(f"format version {version[0]}.{version[1]} is not one numpy reads")
            with warnings.catch_warnings():  # a header written by Python 2: read all the same
                warnings.simplefilter("ignore")
                shape, _, dtype = read(fh)
        except _HEADER_ERRORS as exc:
            reason = "cannot parse the header" if isinstance(exc, tokenize.TokenError) else _brief(exc)
            raise InputError(f"{bad} ({reason})") from None
        return shape, dtype, fh.tell(), size


def npy_header(path: str | os.PathLike[str]) -> tuple[tuple[int, ...], np.dtype]:
    """The shape and dtype a ``.npy`` file's header declares, read without loading the array, and
    checked (ValueError naming the file and the problem): the path by :func:`input_file`; the file
    not empty, not a zip archive (an ``.npz``), a header numpy reads (format 1.0, 2.0 or 3.0); no
    Python objects in the dtype (their pickles are never to be read); no negative dimension; and as
    many bytes after the header as the shape and dtype need, so a tiny file whose header claims
    10**12 rows is refused before anything is allocated or memory-mapped."""
    target = input_file(path, ".npy file")
    shown = _shown(str(target))
    bad = f"{shown}: not a readable .npy array"
    try:
        shape, dtype, offset, size = _read_header(target, bad)
    except OSError as exc:
        raise InputError(f"{shown}: cannot be read ({exc.strerror or exc})") from None
    if dtype.hasobject:
        raise InputError(f"{shown}: the array holds Python objects ({dtype}), which are not read")
    if any(n < 0 for n in shape):
        raise InputError(f"{bad} (the header gives the shape {shape})")
    values, have = math.prod(shape), size - offset
    if values * dtype.itemsize > have:
        raise InputError(
            f"{shown}: the header claims {values} values but the file holds {have} bytes "
            f"({dtype}, {dtype.itemsize} bytes a value): the file is cut short or not a .npy array"
        )
    return tuple(shape), dtype
