"""``yumi-pin atlas``: random starts projected onto an arm's singular set and classified (the case
fractions, the unlisted fraction, the lowest rank), for one arm or several side by side."""

from __future__ import annotations

import argparse
import contextlib
import importlib.util
import sys
from collections.abc import Iterator

from yumi_pin.arms import ARMS, Arm
from yumi_pin.atlas import atlas, default_slices
from yumi_pin.cli.args import UsageError, add_arm, arm_of, one_line, whole_number
from yumi_pin.cli.atlas_output import plot_cases, plot_slices, write_report
from yumi_pin.cli.batch import progress_bar
from yumi_pin.cli.json_output import dumps
from yumi_pin.files import output_folder

__all__ = ["add_commands"]

#: Largest --samples (a sanity bound: 1e6 starts take hours).
MAX_SAMPLES = 10**6


def _arms(args: argparse.Namespace) -> list[Arm]:
    if args.urdf is None and args.arm is not None and "," in args.arm:
        names = [n.strip() for n in args.arm.split(",")]
        unknown = [n for n in names if n not in ARMS]
        if unknown or len(set(names)) != len(names):
            raise UsageError(f"--arm {args.arm!r}: name built-in arms once each ({', '.join(ARMS)})")
        return [ARMS[n] for n in names]
    return [arm_of(args)]


@contextlib.contextmanager
def _dask(address: str | None, workers: int) -> Iterator[bool]:
    if address is None:
        yield False
        return
    if importlib.util.find_spec("distributed") is None:
        raise UsageError("--dask needs dask and distributed: pip install 'yumi-pin[dask]'")
    from distributed import Client, LocalCluster

    if address == "local":
        with (
            LocalCluster(
                n_workers=workers, threads_per_worker=1, host="127.0.0.1", dashboard_address=None
            ) as cluster,
            Client(cluster),
        ):
            yield True
        return
    try:
        client = Client(address, timeout="10s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise UsageError(f"--dask {address!r}: cannot reach the scheduler ({exc})") from None
    with client:
        yield True


def atlas_command(args: argparse.Namespace) -> int:
    arms = _arms(args)
    out = None
    if args.out is not None:
        if not args.out.strip():
            raise UsageError("--out needs a folder name")
        if importlib.util.find_spec("matplotlib") is None:
            raise UsageError("--out draws plots and needs matplotlib: pip install 'yumi-pin[plot]'")
        try:
            out = output_folder(args.out, "--out folder")
        except ValueError as exc:
            raise UsageError(str(exc)) from None
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UsageError(
                f"--out {args.out!r}: cannot create the folder ({exc.strerror or exc})"
            ) from None
    results = []
    with _dask(args.dask, args.workers) as on_dask:
        for arm in arms:
            if not args.quiet and sys.stderr.isatty():
                print(
                    f"{arm.name}: projecting {args.samples} starts onto the singular set ...", file=sys.stderr
                )
            try:
                with progress_bar(None, args.quiet, "landings") as advance:
                    results.append(
                        atlas(
                            arm,
                            samples=args.samples,
                            seed=args.seed,
                            within_limits=args.within_limits,
                            workers=args.workers,
                            dask=on_dask,
                            progress=advance,
                        )
                    )
            except ValueError as exc:
                raise UsageError(str(exc)) from None
    if args.json:
        payload = results[0].to_dict() if len(results) == 1 else {"atlases": [a.to_dict() for a in results]}
        print(dumps(payload, indent=2))
    else:
        for a in results:
            write_report(a, sys.stdout)
    if out is not None:
        tag = "-".join(a.arm.name for a in results)
        plot_cases(results, out / f"atlas-cases-{tag}.png")
        written = [out / f"atlas-cases-{tag}.png"]
        for a in results:
            (out / f"atlas-{a.arm.name}.json").write_text(
                dumps(a.to_dict(), indent=2) + "\n", encoding="utf-8"
            )
            plot_slices(
                default_slices(a.arm, steps=args.slice_steps, workers=args.workers),
                out / f"atlas-slices-{a.arm.name}.png",
            )
            written += [out / f"atlas-{a.arm.name}.json", out / f"atlas-slices-{a.arm.name}.png"]
        if not args.json:
            print("wrote " + one_line(", ".join(str(p) for p in written)))
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``atlas``."""
    p = sub.add_parser(
        "atlas",
        help="project random poses onto the singular set and count the cases they land in (degrees)",
        description="Project random starts onto the arm's singular set (the nearest singular pose of "
        "each) and classify each landing: the count and fraction of each case, the unlisted fraction "
        "(singular in none of the arm's cases), the ranks and lost DOFs, one example pose (deg) each. "
        "--arm takes one built-in arm or several separated by commas (yumi,iiwa).",
    )
    add_arm(p)
    p.add_argument(
        "--samples",
        type=whole_number(1, MAX_SAMPLES, "--samples"),
        default=300,
        metavar="N",
        help="random starts (default 300)",
    )
    p.add_argument(
        "--seed",
        type=whole_number(0, 2**63 - 1, "--seed"),
        default=0,
        metavar="S",
        help="seed of the starts (default 0)",
    )
    p.add_argument(
        "--within-limits",
        action="store_true",
        help="starts within the joint limits; keep landings within them",
    )
    p.add_argument("--json", action="store_true", help="print the atlas as JSON (poses in degrees)")
    p.add_argument(
        "--out",
        metavar="DIR",
        help="write the case histogram, the joint-space slices (PNG) and the JSON here",
    )
    p.add_argument(
        "--slice-steps",
        type=whole_number(3, 721, "--slice-steps"),
        default=61,
        metavar="N",
        help="grid values per swept joint in the slices (default 61)",
    )
    p.add_argument(
        "--workers",
        type=whole_number(1, 1024, "--workers"),
        default=1,
        metavar="N",
        help="processes (default 1)",
    )
    p.add_argument(
        "--dask",
        metavar="ADDRESS",
        help="run on a Dask scheduler at ADDRESS, or 'local' for a loopback cluster of --workers",
    )
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=atlas_command)
