"""A sweep split into chunks, run on Dask's distributed scheduler (docs/distributed-sweeps.md).

`agebot sweep` evaluates every design of a sweep file on one machine. The same designs, in
chunks of consecutive indices, can run wherever a Dask worker runs: each task reads the sweep
file (so every worker needs the sweep file, its robot and its scenarios at the same path, e.g.
on a shared file system) and evaluates designs ``start..end`` with the GIL released. The rows
come back as `designs.csv` has them, so the assembled table equals the single-machine file row
for row (tests/test_distributed_sweep.py checks it on a local cluster).

    >>> from dask.distributed import Client, LocalCluster
    >>> from agebot.distributed_sweep import run_on_dask, write_designs_csv
    >>> with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
    ...     header, rows = run_on_dask(client, "sweeps/agebot-2scara.yaml", chunk_size=5)
    >>> write_designs_csv("agebot-out/sweep/designs.csv", header, rows)

This module does not import Dask: `run_on_dask` takes a client (anything with
``submit``/``gather`` of `distributed.Client`'s shape), so the package does not depend on it.
"""

import csv
import os
from typing import Any, List, Sequence, Tuple, Union

from ._agebot import Sweep

PathLike = Union[str, "os.PathLike[str]"]


def chunks(count: int, size: int) -> List[Tuple[int, int]]:
    """`[(start, end), ...]`: ``0..count`` cut into consecutive ranges of at most `size`
    designs (the last may be shorter), in order. Raises ValueError for a `size` below 1 or a
    negative `count`."""
    if size < 1:
        raise ValueError(f"a chunk holds at least one design, not {size}")
    if count < 0:
        raise ValueError(f"a sweep has no negative number of designs ({count})")
    return [(start, min(start + size, count)) for start in range(0, count, size)]


def evaluate_chunk(path: PathLike, start: int, end: int) -> List[List[str]]:
    """Designs ``start..end`` of the sweep file at `path`, evaluated (GIL released), as the
    rows of `designs.csv`: the task a worker runs. Reads the sweep file itself, so that only
    the path and two integers travel to the worker."""
    return Sweep.from_path(os.fspath(path)).rows(start, end)


def run_on_dask(
    client: Any, path: PathLike, chunk_size: int = 8
) -> Tuple[List[str], List[List[str]]]:
    """Runs every design of the sweep file at `path` on the Dask `client`'s workers, one task
    per chunk of `chunk_size` designs, and returns `(header, rows)` of `designs.csv`, the rows
    in design order whatever order the chunks finished in. The sweep file is read here first,
    so that a bad file raises `agebot.ModelError` before anything is submitted."""
    path = os.path.abspath(os.fspath(path))
    sweep = Sweep.from_path(path)
    futures = [
        client.submit(evaluate_chunk, path, start, end, pure=False)
        for start, end in chunks(len(sweep), chunk_size)
    ]
    rows: List[List[str]] = []
    for chunk in client.gather(futures):
        rows.extend(chunk)
    return sweep.header, rows


def write_designs_csv(path: PathLike, header: Sequence[str], rows: Sequence[Sequence[str]]) -> None:
    """Writes `header` and `rows` as `agebot sweep` writes `designs.csv`: comma-separated,
    fields quoted only where needed, lines ending in a line feed."""
    with open(path, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n", quoting=csv.QUOTE_MINIMAL)
        writer.writerow(header)
        writer.writerows(rows)
