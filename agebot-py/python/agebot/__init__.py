"""agebot: kineto-static models of serio-parallel robot manipulators (docs/library.md).

    >>> import agebot
    >>> robot = agebot.Robot.from_path("robots/agebot.yaml")
    >>> arm = robot.part("arm")
    >>> e = arm.evaluate(q=[0.2, 0.3, -0.5, 0.4])
    >>> e["gravity"]          # numpy float64 array, N or N m

`Part.evaluate` returns the object `agebot eval --json` prints (docs/eval-json.md) as a dict;
errors raise `ModelError` (a `ValueError`) with the command line's message. `Sweep` reads a
sweep file and evaluates ranges of its designs (`agebot.distributed_sweep` runs them on Dask).
"""

from ._agebot import ModelError, Part, Robot, Sweep, __version__

__all__ = ["ModelError", "Part", "Robot", "Sweep", "__version__"]
