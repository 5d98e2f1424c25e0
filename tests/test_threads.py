"""Threads: the package keeps no shared mutable state, so concurrent calls give the sequential results."""

from __future__ import annotations

import json
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import yumi_pin
import yumi_pin.errors
import yumi_pin.seed
from yumi_pin.arms.yumi import variant


def _work(poses: np.ndarray, arm) -> list:
    out = []
    for q in poses:
        c = yumi_pin.classify(q, arm=arm)
        try:
            psi = yumi_pin.arm_angle(q, arm=arm)
        except yumi_pin.errors.RepresentationSingularityError:
            psi = None
        out.append((json.dumps(c.to_dict(), sort_keys=True), yumi_pin.fk(q, arm=arm).tobytes(), psi))
    return out


def test_four_threads_give_exactly_the_sequential_results(random_poses):
    examples = np.array([ex.q for ex in yumi_pin.seed.paper_examples()])
    srs = variant(a=0, b=0, c=0)
    # four different workloads: singular examples, random poses, their mixture, another arm
    jobs = [
        (examples[:6], None),
        (random_poses(6), None),
        (np.vstack([examples[10:13], random_poses(3)]), None),
        (random_poses(6), srs),
    ]
    sequential = [_work(poses, arm) for poses, arm in jobs]
    start = threading.Barrier(len(jobs))

    def run(job):
        start.wait()  # all four at once
        return _work(*job)

    with ThreadPoolExecutor(max_workers=len(jobs)) as pool:
        concurrent = list(pool.map(run, jobs))
    assert concurrent == sequential
    assert any('"singular": true' in r[0] for r in sequential[0])  # the singular work really ran
