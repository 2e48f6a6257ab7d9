"""A design sweep on a Dask cluster (docs/sweeps.md): ``screwmesh sweep`` run shard by shard on the
workers, each shard's result lines sent back and merged by ``screwmesh sweep merge`` into the bytes
one unsharded run writes.

The workers run the command line, not the extension: a worker needs the ``screwmesh`` executable
(``exe``, ``$SCREWMESH_EXE`` or ``screwmesh`` on its PATH) and the task file at the same path (a
shared file system), nothing else. A ``LocalCluster`` and a cluster of many machines take the same
calls::

    from dask.distributed import Client, LocalCluster
    from screwmesh.sweep import dask_sweep
    with LocalCluster(n_workers=4, threads_per_worker=1) as cluster, Client(cluster) as client:
        dask_sweep(client, "tasks.jsonl", "results.jsonl", shards=64, what="design")

This module imports neither the extension nor Dask at import time, so that it loads anywhere.
"""

import os
import shutil
import subprocess
import tempfile

__all__ = ["dask_sweep", "executable", "merge", "sweep_shard"]


def executable(exe=None):
    """The screwmesh executable: exe, else $SCREWMESH_EXE, else ``screwmesh`` on PATH."""
    found = exe or os.environ.get("SCREWMESH_EXE") or shutil.which("screwmesh")
    if not found:
        raise FileNotFoundError("no screwmesh executable: give exe, set SCREWMESH_EXE or put screwmesh on PATH")
    return found


def _run(args):
    done = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    if done.returncode != 0:
        raise RuntimeError(done.stderr.decode(errors="replace").strip() or f"{args[:2]} exited {done.returncode}")


def sweep_shard(tasks, shard, count, what="synth", exe=None, threads=1):
    """Shard ``shard`` of ``count`` (1 ≤ shard ≤ count) of the task file at path ``tasks``, swept at
    ``what`` ("synth", "design" or "print") with ``threads`` threads: its result lines, as bytes."""
    with tempfile.TemporaryDirectory(prefix="screwmesh-shard-") as folder:
        out = os.path.join(folder, "results.jsonl")
        _run([executable(exe), "sweep", os.fspath(tasks), "--out", out, "--shard", f"{shard}/{count}",
              "--what", what, "--threads", str(threads)])
        with open(out, "rb") as f:
            return f.read()


def merge(paths, out, exe=None):
    """``screwmesh sweep merge PATHS... --out OUT``: the shards' results in one file, in task order."""
    _run([executable(exe), "sweep", "merge", *map(os.fspath, paths), "--out", os.fspath(out)])


def dask_sweep(client, tasks, out, shards, what="synth", exe=None, threads=1):
    """The sweep of the task file at ``tasks`` as ``shards`` Dask tasks of ``client`` (a
    ``dask.distributed.Client``), merged into ``out``. Each shard's lines are written to a local
    file as it completes, so that the caller holds one shard at a time. Returns ``out``."""
    from dask.distributed import as_completed

    tasks = os.path.abspath(os.fspath(tasks))
    futures = client.map(sweep_shard, [tasks] * shards, range(1, shards + 1), [shards] * shards,
                         what=what, exe=exe, threads=threads, pure=False)
    with tempfile.TemporaryDirectory(prefix="screwmesh-sweep-") as folder:
        paths = []
        for future in as_completed(futures):
            path = os.path.join(folder, f"shard-{futures.index(future) + 1}.jsonl")
            with open(path, "wb") as f:
                f.write(future.result())
            future.release()
            paths.append(path)
        merge(sorted(paths), out, exe)
    return out
