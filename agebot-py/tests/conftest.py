"""Shared helpers: the repository's root, the command line's binary, the bundled robots."""

import json
import os
import pathlib
import re
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
ROBOTS = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "robots").glob("*.yaml")) + [
    "robots/ur5.urdf"
]


def agebot_binary():
    """The `agebot` binary: $AGEBOT_BIN, or the workspace's debug build."""
    path = os.environ.get("AGEBOT_BIN", str(ROOT / "target" / "debug" / "agebot"))
    if not os.path.exists(path):
        pytest.fail(f"no agebot binary at {path}: run `cargo build` first (or set AGEBOT_BIN)")
    return path


def cli(args):
    """Runs `agebot eval ARGS` in the repository's root: (exit status, stdout, stderr)."""
    p = subprocess.run(
        [agebot_binary(), "eval", *args], cwd=ROOT, capture_output=True, text=True
    )
    return p.returncode, p.stdout, p.stderr


def cli_json(args):
    """`agebot eval ARGS --json`'s object; fails the test on an error."""
    rc, out, err = cli([*args, "--json"])
    assert rc == 0, f"agebot eval {' '.join(args)}: {err}"
    return json.loads(out)


def csv(values):
    return ",".join(repr(float(v)) for v in values)


def angle(token):
    """A value of a description: a number, or an angle with its unit (`17deg`)."""
    import math

    t = token.strip()
    for suffix, scale in (("deg", math.pi / 180), ("°", math.pi / 180), ("rad", 1.0)):
        if t.endswith(suffix):
            return float(t[: -len(suffix)]) * scale
    return float(t)


def platform_home(robot_path, m):
    """A parallel part's `home:` of m values in the file, else zeros (a level platform)."""
    text = (ROOT / robot_path).read_text()
    for h in re.findall(r"home:\s*\[([^\]]*)\]", text):
        v = [angle(t) for t in h.split(",")]
        if len(v) == m:
            return v
    return [0.0] * m
