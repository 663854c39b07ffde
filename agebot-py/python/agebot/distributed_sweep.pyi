"""Type stubs of `agebot.distributed_sweep` (docs/distributed-sweeps.md)."""

from os import PathLike
from typing import Any, List, Sequence, Tuple, Union

def chunks(count: int, size: int) -> List[Tuple[int, int]]:
    """``0..count`` cut into consecutive `(start, end)` ranges of at most `size` designs."""

def evaluate_chunk(path: Union[str, PathLike[str]], start: int, end: int) -> List[List[str]]:
    """Designs ``start..end`` of the sweep file, evaluated, as rows of `designs.csv`."""

def run_on_dask(
    client: Any, path: Union[str, PathLike[str]], chunk_size: int = 8
) -> Tuple[List[str], List[List[str]]]:
    """Every design of the sweep on the Dask client's workers: `(header, rows)` of
    `designs.csv`, rows in design order."""

def write_designs_csv(
    path: Union[str, PathLike[str]], header: Sequence[str], rows: Sequence[Sequence[str]]
) -> None:
    """Writes `designs.csv` as `agebot sweep` does."""
