"""Bad input raises agebot.ModelError (a ValueError) with the command line's message, never a
crash."""

import math
import os

import pytest

import agebot
from conftest import ROOT, cli


def cli_message(args):
    """The command line's message for ARGS: stderr, without the `error: ` a request error
    starts with (a description's diagnostics are printed as they are, `error: ` included in
    their rendering, as the package's message has them)."""
    rc, out, err = cli(args)
    assert rc == 1 and out == ""
    err = err.rstrip("\n")
    return err.removeprefix("error: ") if "\n" not in err else err


def test_model_error_is_a_value_error():
    assert issubclass(agebot.ModelError, ValueError)


def test_malformed_yaml(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nserial:\n  - name: arm\n    joints:\n      - {name: q1, type: revolute, a: oops}\n")
    with pytest.raises(agebot.ModelError) as e:
        agebot.Robot.from_path(bad)
    message = str(e.value)
    assert f"{bad}:5" in message, message  # file:line
    assert message == cli_message([str(bad), "--q", "0", "--json"])


def test_missing_file():
    with pytest.raises(agebot.ModelError) as e:
        agebot.Robot.from_path(ROOT / "robots" / "no-such-robot.yaml")
    assert "no-such-robot.yaml" in str(e.value)


def test_wrong_length_q():
    robot = agebot.Robot.from_path(str(ROOT / "robots/puma560.yaml"))
    with pytest.raises(agebot.ModelError) as e:
        robot.part("arm").evaluate(q=[0.1, 0.2])
    rc, _, err = cli(["robots/puma560.yaml", "--q", "0.1,0.2", "--json"])
    # The CLI names the file as given on its command line (relative here).
    assert str(e.value).endswith("--q has 2 values, the part has 6 joints")
    assert err.strip().endswith("--q has 2 values, the part has 6 joints")


def test_wrong_length_and_misplaced_values_match_the_cli():
    import os

    os.chdir(ROOT)
    robot = agebot.Robot.from_path("robots/agebot.yaml")
    cases = [
        ("arm", dict(q=[0.1]), ["--q", "0.1"]),
        ("arm", dict(q=[0.1] * 4, xd=[0.0] * 4), ["--q", "0.1,0.1,0.1,0.1", "--xd", "0,0,0,0"]),
        ("arm", dict(q=[0.1] * 4, tau=[1.0]), ["--q", "0.1,0.1,0.1,0.1", "--tau", "1"]),
        ("wrist", dict(x=[0.0, 0.0]), ["--x", "0,0"]),
        ("wrist", dict(x=[0.0] * 3, all_solutions=True), ["--x", "0,0,0", "--all-solutions"]),
        ("wrist", dict(x=[0.0] * 3, wrench=[0.0] * 6), ["--x", "0,0,0", "--wrench", "0,0,0,0,0,0"]),
    ]
    for part, kwargs, flags in cases:
        with pytest.raises(agebot.ModelError) as e:
            robot.part(part).evaluate(**kwargs)
        assert str(e.value) == cli_message(["robots/agebot.yaml", "--part", part, *flags, "--json"]), flags
    assert len(cases) == 6


def test_unknown_part():
    import os

    os.chdir(ROOT)
    robot = agebot.Robot.from_path("robots/agebot.yaml")
    with pytest.raises(agebot.ModelError) as e:
        robot.part("amr")
    assert str(e.value) == cli_message(["robots/agebot.yaml", "--part", "amr", "--q", "0", "--json"])
    assert "its parts: `arm`, `wrist`" in str(e.value)


def test_whole_robot_errors_are_the_clis():
    os.chdir(ROOT)  # the command line runs in the root: the messages name the same path
    robot = agebot.Robot.from_path("robots/agebot.yaml")
    whole = robot.part("all")
    for kwargs, flags in [
        (dict(q=[0.0] * 7, qdd=[0.0] * 7), ["--q", "0,0,0,0,0,0,0", "--qdd", "0,0,0,0,0,0,0"]),
        (dict(q=[0.1, 0.2]), ["--q", "0.1,0.2"]),
        (dict(xd=[0.0] * 7), ["--xd", "0,0,0,0,0,0,0"]),
        (dict(q=[0.1, 0.2, -0.3, 0.4, 10.0, 10.0, 10.0]), ["--q", "0.1,0.2,-0.3,0.4,10,10,10"]),
    ]:
        with pytest.raises(agebot.ModelError) as e:
            whole.evaluate(**kwargs)
        assert str(e.value) == cli_message(["robots/agebot.yaml", "--part", "all", *flags, "--json"]), flags


def test_non_finite_input_is_refused():
    robot = agebot.Robot.from_path(str(ROOT / "robots/puma560.yaml"))
    arm = robot.part("arm")
    for bad in (math.nan, math.inf):
        with pytest.raises(agebot.ModelError, match="value 3 .* is not finite"):
            arm.evaluate(q=[0.0, 0.0, bad, 0.0, 0.0, 0.0])


def test_overflowing_result_is_refused_with_the_cli_message():
    import os

    os.chdir(ROOT)
    robot = agebot.Robot.from_path("robots/puma560.yaml")
    qd = [1e200] * 6
    with pytest.raises(agebot.ModelError) as e:
        robot.part("arm").evaluate(q=[0.0] * 6, qd=qd)
    assert str(e.value) == cli_message(
        ["robots/puma560.yaml", "--q", "0,0,0,0,0,0", "--qd", ",".join(["1e200"] * 6), "--json"]
    )


def test_bad_elbow_and_bad_types():
    robot = agebot.Robot.from_path(str(ROOT / "robots/agebot.yaml"))
    with pytest.raises(agebot.ModelError, match="positive"):
        robot.part("arm").evaluate(x=[0.3, 2.0, 0.1, 0.0], elbow="up")
    with pytest.raises(TypeError):
        robot.part("arm").evaluate(q="0,0,0,0")
