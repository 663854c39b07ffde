"""A sweep split into chunks on Dask's distributed scheduler (issue 20, item 5) equals the
single-machine `agebot sweep`'s designs.csv row for row (and byte for byte once written), on
a local cluster: two worker processes on localhost and an in-process cluster of threads
(`processes=False`, where the GIL released by `Sweep.rows` lets the threads run at once).

The sweep (tests/data/two-link-sweep.yaml, 36 designs of a planar two-link arm) has feasible,
infeasible and failed designs, so every kind of row is compared."""

import csv
import subprocess

import pytest

import agebot
from agebot.distributed_sweep import chunks, evaluate_chunk, run_on_dask, write_designs_csv
from conftest import ROOT, agebot_binary

try:
    import distributed
except ImportError as e:  # not a skip: CI installs it (.ci/run), and a skip would hide the test
    raise ImportError(
        "the distributed-sweep test needs Dask: pip install 'dask[distributed]'"
    ) from e

SWEEP = ROOT / "agebot-py" / "tests" / "data" / "two-link-sweep.yaml"


@pytest.fixture(scope="module")
def cli_designs(tmp_path_factory):
    """designs.csv of `agebot sweep` on one machine: its text and its rows."""
    out = tmp_path_factory.mktemp("sweep")
    p = subprocess.run(
        [agebot_binary(), "sweep", str(SWEEP), "--out", str(out)],
        cwd=ROOT, capture_output=True, text=True,
    )
    assert p.returncode == 0, p.stderr
    text = (out / "designs.csv").read_text()
    with open(out / "designs.csv", newline="") as f:
        rows = list(csv.reader(f))
    return text, rows


def test_the_sweep_has_every_kind_of_row(cli_designs):
    _, rows = cli_designs
    status = [r[rows[0].index("status")] for r in rows[1:]]
    assert len(status) == 36
    for kind in ("feasible", "infeasible", "failed"):
        assert status.count(kind) >= 3, (kind, status)


def test_chunks_cover_the_designs_once_in_order():
    assert chunks(10, 4) == [(0, 4), (4, 8), (8, 10)]
    assert chunks(8, 4) == [(0, 4), (4, 8)]
    assert chunks(0, 4) == []
    for n in range(0, 40):
        for size in range(1, 12):
            covered = [i for s, e in chunks(n, size) for i in range(s, e)]
            assert covered == list(range(n))
    with pytest.raises(ValueError):
        chunks(5, 0)


@pytest.mark.parametrize("processes", [False, True], ids=["threads", "processes"])
def test_chunked_on_a_local_cluster_equals_the_single_machine_csv(cli_designs, processes, tmp_path):
    text, rows = cli_designs
    # Localhost only: worker processes talk TCP on 127.0.0.1; threads in this process talk
    # in-process (Dask refuses a host for that transport).
    where = {"host": "127.0.0.1"} if processes else {}
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=processes, dashboard_address=None, **where
    ) as cluster, distributed.Client(cluster) as client:
        # 7 does not divide 36: the last chunk is shorter.
        header, chunked = run_on_dask(client, SWEEP, chunk_size=7)
        assert len(client.scheduler_info()["workers"]) == 2
    assert header == rows[0]
    assert len(chunked) == len(rows) - 1 == 36
    for got, want in zip(chunked, rows[1:]):
        assert got == want
    write_designs_csv(tmp_path / "designs.csv", header, chunked)
    assert (tmp_path / "designs.csv").read_text() == text


def test_a_chunk_is_its_rows_of_the_whole(cli_designs):
    _, rows = cli_designs
    assert evaluate_chunk(SWEEP, 12, 15) == rows[13:16]
    assert agebot.Sweep.from_path(SWEEP).rows(36, 36) == []


def test_bad_ranges_and_bad_files_raise_model_error(tmp_path):
    sweep = agebot.Sweep.from_path(SWEEP)
    assert len(sweep) == sweep.design_count == 36
    for start, end in [(5, 3), (0, 37), (36, 40)]:
        with pytest.raises(agebot.ModelError, match="not a range of its 36 designs"):
            sweep.rows(start, end)
    bad = tmp_path / "bad.yaml"
    bad.write_text((SWEEP.read_text()).replace("steps: 6", "steps: 1", 1).replace(
        "robot: two-link.yaml", f"robot: {SWEEP.parent / 'two-link.yaml'}").replace(
        "scenarios: [two-link-move.yaml]", f"scenarios: [{SWEEP.parent / 'two-link-move.yaml'}]"))
    with pytest.raises(agebot.ModelError, match=r"bad\.yaml:\d+:\d+") as e:
        agebot.Sweep.from_path(bad)
    assert "a grid over a range needs `steps`, at least 2" in str(e.value)
