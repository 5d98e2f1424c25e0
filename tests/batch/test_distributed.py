"""A real Dask cluster on loopback: two worker processes classify a few thousand poses, as in-process."""

import numpy as np
import pytest

from yumi_pin import YUMI
from yumi_pin.batch import check_path, classify_batch
from yumi_pin.seed import paper_examples

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    )
    with cluster, distributed.Client(cluster) as c:
        yield c


def test_a_two_worker_cluster_classifies_like_this_process(client):
    rng = np.random.default_rng(41)
    ex = np.array([e.q for e in paper_examples()])
    q = np.vstack([ex, rng.uniform(YUMI.lower, YUMI.upper, (3000, 7))])
    assert len(client.scheduler_info()["workers"]) == 2
    with distributed.get_task_stream(client) as stream:
        remote = classify_batch(da.from_array(q, chunks=(600, 7)))
    local = classify_batch(q)
    for name in ("q", "flagged", "rank", "singular", "listed", "cases", "circuits", "clearance"):
        np.testing.assert_array_equal(getattr(remote, name), getattr(local, name))
    np.testing.assert_allclose(remote.distance, local.distance, rtol=0, atol=1e-9, equal_nan=True)
    assert remote.singular[: len(ex)].sum() == len(ex) - 1  # every example but Fig. 4
    # the blocks ran on both worker processes, not in this one
    assert len({task["worker"] for task in stream.data}) == 2


def test_check_path_on_a_dask_array(client):
    a = np.radians([10, -60, 40, -70, 40, 50, 0])
    b = np.radians([40, -40, 70, -50, 70, 70, 20])
    q = a + (b - a) * np.linspace(0, 1, 50)[:, None]
    remote = check_path(da.from_array(q, chunks=(20, 7)))
    local = check_path(q)
    assert remote.meets_singularity == local.meets_singularity is False
    np.testing.assert_array_equal(remote.classification.singular, local.classification.singular)
    np.testing.assert_array_equal(remote.config, local.config)
