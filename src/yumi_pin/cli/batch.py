"""The batch commands: ``classify --file`` on the batch engine, and ``check-path``.

Files are read, classified and written a chunk at a time (:mod:`yumi_pin.pose_files`,
:mod:`yumi_pin.cli.batch_output`), so memory stays flat on a file of ten million rows. A progress
bar (tqdm, when installed) goes to stderr when it is a terminal, unless ``--quiet``.
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import math
import sys
from collections.abc import Iterator
from typing import TextIO

import numpy as np

from yumi_pin.arms import YUMI, Arm
from yumi_pin.batch import check_path, classify_batch
from yumi_pin.cli.args import UsageError, add_arm, add_tol, arm_of, non_negative, plot_path, whole_number
from yumi_pin.cli.batch_output import make_writer, path_summary, plot_path_report, write_samples
from yumi_pin.cli.joint_order import JointOrder, add_abb
from yumi_pin.cli.json_output import dumps
from yumi_pin.cli.limits import add_strict_limits, check_stack_limits, describe_outside, warn
from yumi_pin.files import output_file
from yumi_pin.pose_files import checked_pose_chunks, count_poses, read_poses
from yumi_pin.singularities.screening import ENGINES, engine_of

__all__ = [
    "add_batch_options",
    "add_commands",
    "check_path_command",
    "classify_file",
    "open_output",
    "progress_bar",
]


def add_batch_options(p: argparse.ArgumentParser) -> None:
    """``--workers``, ``--engine``, ``--quiet``: how the batch engine runs."""
    p.add_argument(
        "--workers",
        type=whole_number(1, 1024, "--workers"),
        default=1,
        metavar="N",
        help="processes for the full analysis of the poses screening flags (default 1)",
    )
    p.add_argument(
        "--engine",
        choices=ENGINES,
        default="auto",
        help="screening kernel: numba (compiled; the 'fast' extra) or numpy; auto picks numba when installed "
        "and the chunk is large enough to pay for loading it",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar on stderr")


@contextlib.contextmanager
def progress_bar(total: int | None, quiet: bool, what: str = "poses") -> Iterator:
    """A tqdm bar on stderr when it is a terminal (and not ``quiet``); a no-op callable otherwise."""
    bar = None
    if not quiet and sys.stderr.isatty():
        try:
            from tqdm import tqdm
        except ImportError:  # the optional 'progress' extra
            tqdm = None
        if tqdm is not None:
            bar = tqdm(total=total, unit=" " + what, file=sys.stderr, smoothing=0.1)
    try:
        yield (bar.update if bar is not None else (lambda n: None))
    finally:
        if bar is not None:
            bar.close()


@contextlib.contextmanager
def open_output(path: str | None) -> Iterator[TextIO]:
    """``path`` opened for writing (UTF-8), or stdout for None or ``-``."""
    if path is None or path == "-":
        yield sys.stdout
        return
    try:
        target = output_file(path)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    try:
        handle = target.open("w", encoding="utf-8", newline="")
    except OSError as exc:
        raise UsageError(f"{target}: cannot write ({exc.strerror or exc})") from None
    with handle:
        yield handle


def _engine(name: str, poses: int) -> str:
    """The engine ``name`` means for a file of ``poses`` poses, decided once for the whole file
    (:func:`yumi_pin.singularities.screening.engine_of`: ``auto`` takes the numpy kernel where
    loading the compiled one would cost more than it saves); numba checked installed for ``numba``."""
    try:
        return engine_of(name, poses)
    except ImportError as exc:
        raise UsageError(str(exc)) from None


def classify_file(args: argparse.Namespace, kind: str, arm: Arm = YUMI) -> int:
    """``classify --file``: every pose of the file, through the batch engine, written as ``kind``."""
    if args.engine == "numba":
        _engine(args.engine, 0)  # checked before the file is read
    order = JointOrder.of(args, arm)
    chunks = iter(checked_pose_chunks(args.file, args.rad, arm, abb=order.abb, abb_name="--abb"))
    first = next(chunks)  # a bad file fails before anything is written
    poses = count_poses(args.file)
    engine = _engine(args.engine, poses)
    outside, total, example = 0, 0, None
    with open_output(args.output) as out, progress_bar(poses, args.quiet) as advance:
        writer = make_writer(kind, out, len(first.q[0]), order)
        try:
            for chunk in itertools.chain([first], chunks):
                within = check_stack_limits(args, arm, chunk.q, chunk.labels)
                if example is None and not within.all():
                    k = int(np.flatnonzero(~within)[0])
                    example = f"{chunk.labels[k]}: {describe_outside(arm, chunk.q[k])}"
                outside, total = outside + int((~within).sum()), total + len(within)
                result = classify_batch(
                    chunk.q,
                    tol_deg=args.tol_deg,
                    arm=arm,
                    engine=engine,
                    workers=args.workers,
                    progress=advance,
                )
                writer.write(chunk.labels, result)
        finally:
            writer.close()
    if outside and kind == "table":  # csv and JSON say within_limits per pose
        warn(args, f"{outside} of {total} poses are outside the joint limits (first, {example})")
    return 0


def check_path_command(args: argparse.Namespace) -> int:
    """``check-path FILE``: exit 1 when the path meets a singular pose, 0 when it does not."""
    if args.engine == "numba":
        _engine(args.engine, 0)  # checked before the file is read
    arm = arm_of(args)
    order = JointOrder.of(args, arm)
    if args.plot is not None:
        plot_path(args.plot)  # checked before the work
    poses = read_poses(args.file, args.rad, arm, time_column=True, abb=args.abb, abb_name="--abb")
    q, t, labels = poses.q, poses.t, poses.labels
    engine = _engine(args.engine, len(q))
    within = check_stack_limits(args, arm, q, labels)
    if not within.all() and not args.json:
        k = int(np.flatnonzero(~within)[0])
        warn(
            args,
            f"{int((~within).sum())} of {len(q)} samples are outside the joint limits "
            f"(first, {labels[k]}: {describe_outside(arm, q[k])})",
        )
    with progress_bar(2 * len(q), args.quiet, "steps") as advance:
        try:
            report = check_path(
                q,
                t,
                tol_deg=args.tol_deg,
                jump=math.radians(args.jump_deg),
                arm=arm,
                engine=engine,
                workers=args.workers,
                progress=advance,
            )
        except ValueError as exc:  # the time column (decreasing times)
            raise UsageError(f"{args.file}: {exc}") from None
    if args.samples is not None:
        with open_output(args.samples) as out:
            write_samples(report, out, order)
    if args.plot is not None:
        plot_path_report(report, args.plot)
    if args.json:
        found = report.to_dict(samples=args.samples is None)
        if "sample_by_sample" in found:
            found["sample_by_sample"] = [
                order.annotate(s, {"q_deg": row}) for s, row in zip(found["sample_by_sample"], q, strict=True)
            ]
        print(dumps(found))
    else:
        print("\n".join(path_summary(report, args.file, order)))
    return 1 if report.meets_singularity else 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``check-path``."""
    p = sub.add_parser(
        "check-path",
        help="check a joint trajectory for singular poses, configuration changes and arm-angle jumps; "
        "exits 1 if it meets a singularity",
    )
    p.add_argument(
        "file",
        metavar="FILE",
        help="the samples: .csv with a header q1..q7 (or ABB's rax_1..rax_6, eax_a) and an optional t (s), "
        "or .npy (n x 7, or a structured array with those field names)",
    )
    p.add_argument(
        "--rad", action="store_true", help="joint values in the file are in radians (default degrees)"
    )
    add_abb(
        p,
        "a plain .npy file is in ABB's order (axes 1..6 then axis 7: rax_1..rax_6, eax_a; a .csv header "
        "or .npy field names say their order themselves); joint values are printed in that order too",
    )
    add_strict_limits(p)
    add_tol(p)
    p.add_argument(
        "--jump-deg",
        type=non_negative("degrees"),
        default=10.0,
        metavar="DEG",
        help="an arm-angle change between samples above this is a jump (default 10)",
    )
    p.add_argument("--samples", metavar="PATH", help="write the sample-by-sample report here (CSV, degrees)")
    p.add_argument("--plot", metavar="FILE", help="draw distance to singularity and arm angle against time")
    p.add_argument(
        "--json", action="store_true", help="print the report as JSON (with every sample unless --samples)"
    )
    add_batch_options(p)
    add_arm(p)
    p.set_defaults(func=check_path_command)
