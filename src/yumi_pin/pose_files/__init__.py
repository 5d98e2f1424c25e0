"""Pose files: joint values read from a ``.csv`` (a header naming the joints, optionally t) or a
``.npy``, a chunk at a time, checked line by line.

The joints are named in the seed's order ``q1..q7`` or in ABB's, as RAPID's jointtarget names
them: ``rax_1..rax_6, eax_a`` (axes 1..6, then axis 7, YuMi's q3); any order of the columns, any
case. A CSV header (or the field names of a structured ``.npy``) says which, so a file with ABB's
names needs no ``abb=True``; a plain ``.npy`` (an n x 7 array) is in the seed's order, or ABB's with
``abb=True``. Every chunk handed out is in chain order (the seed's), radians; the file's values are
degrees unless ``radians=True`` (RobotStudio's unit).

:func:`read_poses` reads a whole file; :func:`iter_pose_chunks` reads it a chunk at a time, so
memory stays flat on a file of ten million rows (a ``.npy`` is memory-mapped), and
:func:`checked_pose_chunks` reads the whole file once first, so a bad line is refused before any
work starts. A bad row raises :class:`PoseFileError` (an :class:`yumi_pin.InputError`) naming the
file and the line (``.csv``, 1-based) or row (``.npy``, 0-based), after the rows before it have been
handed out.

Any file is refused in one line, never a traceback: the path by :func:`yumi_pin.files.input_file`
(missing, a folder, /dev/null ...); a ``.npy``'s header by :func:`yumi_pin.files.npy_header`,
against the file's size, before anything is mapped (no pickles: ``allow_pickle=False``; only real
numbers); a CSV's lines are read at most :data:`MAX_LINE` characters at a time, split at ``\\n``,
``\\r\\n`` and ``\\r`` only (as the csv module does: a form feed or U+2028 inside a line does not
move the line numbers).
"""

from yumi_pin.pose_files.csv_text import MAX_LINE
from yumi_pin.pose_files.reading import (
    CHUNK_ROWS,
    KEPT_ROWS,
    checked_pose_chunks,
    count_poses,
    iter_pose_chunks,
    read_poses,
)
from yumi_pin.pose_files.rows import ABB_NAME, PoseChunk, PoseFileError, joint_bound, too_large

__all__ = [
    "ABB_NAME",
    "CHUNK_ROWS",
    "KEPT_ROWS",
    "MAX_LINE",
    "PoseChunk",
    "PoseFileError",
    "checked_pose_chunks",
    "count_poses",
    "iter_pose_chunks",
    "joint_bound",
    "read_poses",
    "too_large",
]
