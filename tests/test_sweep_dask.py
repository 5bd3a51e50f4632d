"""Sweeps on a dask cluster give the single-process numbers; the one-machine budget points to --scheduler."""

from __future__ import annotations

import json

import numpy as np
import pytest

from symveh import load_model
from symveh.analysis import metrics, roads
from symveh.analysis.sweep import SweepTask, grid_from_ranges, run_sweep

distributed = pytest.importorskip("distributed")
cloudpickle = pytest.importorskip("cloudpickle")  # how dask ships a task to a worker process
pytestmark = pytest.mark.xdist_group("dask")  # one worker holds the cluster


@pytest.fixture(scope="module")
def cluster():
    """Two single-threaded workers, shared by this module's tests (threads: no process start-up to wait for)."""
    with distributed.LocalCluster(n_workers=2, processes=False, threads_per_worker=1, dashboard_address=None) as c:
        yield c


def test_200000_quarter_cars_on_the_cluster_equal_the_single_process_sweep(cluster):
    """Every ride metric of 500 x 400 quarter cars on an ISO class C road (frequency domain).

    Eight frequencies keep it quick: the equality does not depend on how fine
    the PSD integral is.  The task is also sent through cloudpickle, as to a cluster
    of processes.
    """
    qc = load_model("quarter_car")
    grid = grid_from_ranges(["k_s", "c_s"], [np.linspace(1e4, 3e4, 500), np.linspace(500.0, 4000.0, 400)])
    road = roads.parse_road("iso:C,speed=20,seed=1")
    task = SweepTask(qc, grid, {"m_s": 300.0}, road, tuple(metrics.standard_metrics(qc)), points=8)
    local = run_sweep(task)
    remote = run_sweep(cloudpickle.loads(cloudpickle.dumps(task)), cluster.scheduler_address)
    assert grid.size == 200_000 and set(remote) == set(local) == {m.name for m in task.metrics}
    for name in local:
        np.testing.assert_array_equal(remote[name], local[name])
    # Grid order is itertools.product's: design 401 is the second stiffness with the second damping.
    assert grid.columns(401, 402) == {"k_s": grid.values[0][1:2], "c_s": grid.values[1][1:2]}


def test_sweep_command_on_a_scheduler_writes_the_local_json(cli, cluster):
    args = ("sweep", "quarter_car", "--param", "c_s=1000:3000:3", "--param", "k_s=1e4:2e4:2", "--json")
    status, out, _ = cli(*args)
    status2, out2, _ = cli(*args, "--scheduler", cluster.scheduler_address)
    assert status == status2 == 0 and json.loads(out2) == json.loads(out)


def test_one_machine_budget_refuses_and_names_the_scheduler(cli):
    status, out, err = cli("sweep", "quarter_car", "--param", "c_s=1000:9000:100000000")
    assert status == 2 and out == "" and "100,000,000 designs" in err and "--scheduler" in err
