"""`robot.simulate(scenario)` is `agebot simulate`: the same samples as its CSV (which prints
numbers with their shortest round-trip form, so equality is exact), and a bad scenario raises
the command line's message."""

import csv as csvlib
import subprocess

import numpy as np
import pytest

import agebot
from conftest import ROOT, agebot_binary


def cli_csv(robot, scenario, out):
    p = subprocess.run(
        [agebot_binary(), "simulate", robot, scenario, "--out", str(out), "--json"],
        cwd=ROOT, capture_output=True, text=True,
    )
    assert p.returncode == 0, p.stderr
    return out


@pytest.mark.parametrize(
    "robot, scenario",
    [
        ("robots/agebot.yaml", "scenarios/agebot-arm.yaml"),
        ("robots/agebot.yaml", "scenarios/agebot-wrist.yaml"),
        ("robots/delta.yaml", "scenarios/delta-pick-place.yaml"),
    ],
)
def test_simulate_equals_the_cli_csv(robot, scenario, tmp_path):
    sim = agebot.Robot.from_path(ROOT / robot).simulate(ROOT / scenario)
    name = sim["scenario"]
    cli_csv(robot, scenario, tmp_path)
    with open(tmp_path / f"{name}.csv", newline="") as f:
        rows = list(csvlib.reader(f))
    header, values = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    n = len(sim["t"])
    assert values.shape[0] == n and n >= 100
    column = {h.split(" [")[0]: k for k, h in enumerate(header)}
    np.testing.assert_array_equal(values[:, column["t"]], sim["t"])
    for k, c in enumerate(sim["coordinates"]):
        np.testing.assert_array_equal(values[:, column[c]], sim["x"][:, k], err_msg=c)
    compared = 0
    for k, a in enumerate(sim["actuators"]):
        for prefix, key in (("q", "q"), ("static", "static_forces"), ("total", "total_forces")):
            np.testing.assert_array_equal(values[:, column[f"{prefix} {a}"]], sim[key][:, k], err_msg=f"{prefix} {a}")
            compared += n
    assert sim["q"].shape == sim["qd"].shape == sim["qdd"].shape == (n, len(sim["actuators"]))
    assert compared >= 3 * n * 3


def test_a_scenario_for_another_robot_raises_the_clis_message(tmp_path):
    robot = agebot.Robot.from_path(ROOT / "robots/puma560.yaml")
    with pytest.raises(agebot.ModelError, match="agebot-wrist.yaml"):
        robot.simulate(ROOT / "scenarios/agebot-wrist.yaml")
