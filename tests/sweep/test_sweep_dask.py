"""Dask as a sweep's engine (issue 32, python/screwmesh/sweep.py): a LocalCluster of two worker
processes maps the shards of a seeded random sweep, and the merged results are the bytes of one
unsharded run. $SCREWMESH_EXE, $SCREWMESH_SOURCE_DIR and $SWEEP_TASKS (how many) come from ctest."""

import importlib.util
import os
import subprocess

import cloudpickle
import pytest
from dask.distributed import Client, LocalCluster

EXE = os.environ["SCREWMESH_EXE"]
SOURCE = os.environ["SCREWMESH_SOURCE_DIR"]
N = int(os.environ.get("SWEEP_TASKS", "300"))


def load_sweep():
    """python/screwmesh/sweep.py by its path (the extension need not be built), sent to the workers
    by value, as it would be imported there from an installed package."""
    spec = importlib.util.spec_from_file_location("screwmesh_sweep", os.path.join(SOURCE, "python", "screwmesh", "sweep.py"))
    module = importlib.util.module_from_spec(spec)
    import sys
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    cloudpickle.register_pickle_by_value(module)
    return module


@pytest.fixture(scope="module")
def client():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as c:
        yield c


def test_a_dask_map_of_eight_shards_merges_to_the_bytes_of_one_run(tmp_path, client):
    sweep = load_sweep()
    tasks = tmp_path / "tasks.jsonl"
    subprocess.run([EXE, "sweep", "--random", str(N), "--seed", "34", "--out", str(tasks)], check=True)
    subprocess.run([EXE, "sweep", str(tasks), "--out", str(tmp_path / "single.jsonl"), "--threads", "1"], check=True,
                   stdout=subprocess.DEVNULL)
    merged = sweep.dask_sweep(client, tasks, tmp_path / "merged.jsonl", shards=8, exe=EXE)
    single = (tmp_path / "single.jsonl").read_bytes()
    assert single.count(b"\n") == N
    assert (tmp_path / "merged.jsonl").read_bytes() == single
    assert os.fspath(merged) == os.fspath(tmp_path / "merged.jsonl")


def test_a_shard_is_its_share_and_a_failure_says_why(tmp_path):
    sweep = load_sweep()
    tasks = tmp_path / "tasks.jsonl"
    subprocess.run([EXE, "sweep", "--random", "40", "--seed", "35", "--out", str(tasks)], check=True)
    lines = [sweep_line for k in (1, 2, 3) for sweep_line in sweep.sweep_shard(tasks, k, 3, exe=EXE).splitlines()]
    assert len(lines) == 40
    with pytest.raises(RuntimeError, match="--shard"):
        sweep.sweep_shard(tasks, 4, 3, exe=EXE)
