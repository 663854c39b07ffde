"""Type stubs of the agebot package (the Rust extension module `agebot._agebot`)."""

from os import PathLike
from typing import Any, Literal, Optional, Sequence, Union

__version__: str

class ModelError(ValueError):
    """A robot file that cannot be loaded, or a request a part cannot answer; the message is
    the command line's (file:line:column and field, or the file and the value)."""

class Robot:
    """A validated robot description (YAML, or a URDF chain)."""

    @staticmethod
    def from_path(
        path: Union[str, PathLike[str]],
        *,
        base: Optional[str] = None,
        tip: Optional[str] = None,
        gravity: Optional[Sequence[float]] = None,
    ) -> Robot: ...
    @staticmethod
    def from_str(
        origin: str,
        text: str,
        *,
        base: Optional[str] = None,
        tip: Optional[str] = None,
        gravity: Optional[Sequence[float]] = None,
    ) -> Robot: ...
    @property
    def name(self) -> str: ...
    @property
    def parts(self) -> list[str]:
        """The parts' names, as the description lists them."""
    def simulate(self, scenario: Union[str, PathLike[str]]) -> dict[str, Any]:
        """Runs a scenario file as `agebot simulate` does (the interpreter): `scenario`,
        `part`, `coordinates`, `coordinate_units`, `actuators`, `force_units`,
        `position_units` (lists), `t`, `segment` (n), `x`, `xd`, `xdd`, `q`, `qd`, `qdd`,
        `static_forces`, `total_forces` (n x k numpy float64 arrays, SI units, radians)."""
    def part(self, name: str) -> Part:
        """The part `name`, or `"all"` for the whole robot (every part mounted on its parent,
        `agebot eval --part all`); raises ModelError for a name the robot has no part of."""

class Part:
    """A part of a robot: serial, parallel, or the whole robot (`robot.part("all")`)."""

    @property
    def name(self) -> str: ...
    @property
    def kind(self) -> Literal["serial", "parallel", "robot"]: ...
    @property
    def actuated_names(self) -> list[str]:
        """The actuated joints in the order of q (a parallel part's as chain.joint, the whole
        robot's as part.joint)."""
    def evaluate(
        self,
        *,
        q: Optional[Sequence[float]] = None,
        qd: Optional[Sequence[float]] = None,
        qdd: Optional[Sequence[float]] = None,
        x: Optional[Sequence[float]] = None,
        xd: Optional[Sequence[float]] = None,
        xdd: Optional[Sequence[float]] = None,
        tau: Optional[Sequence[float]] = None,
        wrench: Optional[Sequence[float]] = None,
        seed: Optional[Sequence[float]] = None,
        elbow: Optional[Literal["positive", "negative"]] = None,
        all_solutions: bool = False,
    ) -> dict[str, Any]:
        """The keys of `agebot eval --json` (docs/eval-json.md): numpy float64 arrays for
        vectors and matrices, Python scalars, strings and booleans as the JSON has them."""

class Sweep:
    """A sweep file (docs/sweep-format.md), read and checked as `agebot sweep` reads it; its
    designs in the command line's order (deterministic for a seed)."""

    @staticmethod
    def from_path(path: Union[str, PathLike[str]]) -> Sweep:
        """Reads and checks the sweep file, its robot and its scenarios; raises ModelError
        with every problem found, each at its file:line:column."""
    @property
    def design_count(self) -> int:
        """The number of designs (rows of designs.csv)."""
    def __len__(self) -> int: ...
    @property
    def header(self) -> list[str]:
        """designs.csv's header: `design`, the parameters, `status`, the objectives,
        `margin:NAME` per constraint, `reason`."""
    def rows(self, start: int, end: int) -> list[list[str]]:
        """Designs `start..end` (end excluded) evaluated with the GIL released, as designs.csv's
        rows (strings: numbers in their shortest round-trip form, a failed design's reason
        last); raises ModelError for a range outside 0 <= start <= end <= len(sweep)."""
