"""The package's numbers are the command line's: every bundled robot, every serial and
parallel part, several states, every key of `agebot eval --json` (same keys, same order, the
same values: they share the code, so equality is exact)."""

import os

import numpy as np
import pytest

import agebot
from conftest import ROBOTS, ROOT, cli_json, csv, platform_home


# Lists in Python too: names, flags, violations.
LIST_KEYS = {"limit_violations", "joint_names", "task_names", "actuated_names", "x_names", "solutions_within_limits"}


def assert_same(py, js, where):
    """`py` (the package's dict) holds exactly the JSON object `js`; returns the values compared."""
    assert list(py) == list(js), f"{where}: keys differ"
    compared = 0
    for key, want in js.items():
        got = py[key]
        if isinstance(want, dict):  # the whole robot's `parts`
            assert isinstance(got, dict), f"{where}: {key}"
            for name in want:
                compared += assert_same(got.get(name, {}), want[name], f"{where}: {key}.{name}")
            assert list(got) == list(want), f"{where}: {key}: names differ"
        elif key in LIST_KEYS:
            assert isinstance(got, list) and got == want, f"{where}: {key}"
            compared += 1
        elif isinstance(want, list) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in want):
            assert isinstance(got, np.ndarray) and got.dtype == np.float64, f"{where}: {key}"
            assert got.shape == (len(want),), f"{where}: {key} shape"
            np.testing.assert_array_equal(got, np.array(want, dtype=float), err_msg=f"{where}: {key}")
            compared += len(want)
        elif isinstance(want, list) and want and all(isinstance(r, list) for r in want) and all(
            isinstance(v, float) for r in want for v in r
        ) and len({len(r) for r in want}) == 1:
            assert isinstance(got, np.ndarray) and got.dtype == np.float64, f"{where}: {key}"
            assert got.shape == (len(want), len(want[0])), f"{where}: {key} shape"
            np.testing.assert_array_equal(got, np.array(want, dtype=float), err_msg=f"{where}: {key}")
            compared += got.size
        else:
            if isinstance(got, np.ndarray):
                got = got.tolist()
            assert got == want and type(got) is type(want), f"{where}: {key}: {got!r} != {want!r}"
            compared += 1
    return compared


def serial_requests(part, n, m):
    q = [0.1 * (k + 1) * (-1) ** k for k in range(n)]
    qd = [0.2 - 0.05 * k for k in range(n)]
    qdd = [0.3 * (-1) ** k + 0.01 * k for k in range(n)]
    tau = [1.0 + 0.5 * k for k in range(n)]
    wrench = [1.0, -2.0, 3.0, 0.1, -0.2, 0.3]
    yield dict(q=[0.0] * n), ["--q", csv([0.0] * n)]
    yield dict(q=q, qd=qd, qdd=qdd), ["--q", csv(q), "--qd", csv(qd), "--qdd", csv(qdd)]
    yield (
        dict(q=q, qd=qd, qdd=qdd, tau=tau, wrench=wrench),
        ["--q", csv(q), "--qd", csv(qd), "--qdd", csv(qdd), "--tau", csv(tau), "--wrench", csv(wrench)],
    )
    if m == n:  # the IGM and IIGM need as many task coordinates as joints
        x = part.evaluate(q=q)["x"].tolist()
        xd = [0.01 * (k + 1) for k in range(m)]
        yield dict(x=x, xd=xd, all_solutions=True), ["--x", csv(x), "--xd", csv(xd), "--all-solutions"]


def parallel_requests(part, robot_path, m):
    home = platform_home(robot_path, m)
    near = [h + 0.01 * (k + 1) * (-1) ** k for k, h in enumerate(home)]
    xd = [0.05 - 0.01 * k for k in range(m)]
    xdd = [0.1 * (-1) ** k for k in range(m)]
    tau = [0.5 + 0.25 * k for k in range(m)]
    yield dict(x=home), ["--x", csv(home)]
    yield dict(x=near, xd=xd, xdd=xdd), ["--x", csv(near), "--xd", csv(xd), "--xdd", csv(xdd)]
    yield dict(x=near, xd=xd, tau=tau), ["--x", csv(near), "--xd", csv(xd), "--tau", csv(tau)]
    q = part.evaluate(x=near)["q"].tolist()
    yield dict(q=q, seed=near), ["--q", csv(q), "--seed", csv(near)]


def test_every_bundled_part_equals_the_cli():
    os.chdir(ROOT)
    requests = values = 0
    kinds = set()
    for robot_path in ROBOTS:
        robot = agebot.Robot.from_path(robot_path)
        for name in robot.parts:
            part = robot.part(name)
            kinds.add(part.kind)
            n = len(part.actuated_names)
            if part.kind == "serial":
                m = len(part.evaluate(q=[0.0] * n)["x"])
                cases = serial_requests(part, n, m)
            else:
                cases = parallel_requests(part, robot_path, n)
            for kwargs, flags in cases:
                where = f"{robot_path} {name} {flags}"
                want = cli_json([robot_path, "--part", name, *flags])
                got = part.evaluate(**kwargs)
                values += assert_same(got, want, where)
                requests += 1
    # 9 robot files, 14 parts of both kinds, 3-4 states each (49 requests today).
    assert kinds == {"serial", "parallel"}
    assert requests >= 49, requests
    assert values >= 6000, values
    print(f"{requests} requests, {values} values equal")


def test_the_whole_robot_equals_the_cli():
    """`robot.part("all")` is `agebot eval --part all`: by actuators (the whole DGM), by task
    (the whole IGM, with xd the IIGM and the velocity terms, with tau the forward dynamics)."""
    os.chdir(ROOT)
    requests = values = 0
    # The arm's actuators, then the wrist's leg lengths at platform angles (0.05, 0.1, -0.1);
    # the 2SCARA's cranks put its five-bar's point at (0.15, 0.9) m.
    wrist = [0.1445921267793023, 0.15169902474081073, 0.14044034135595265]
    for robot_path, q in (
        ("robots/agebot.yaml", [0.1, 0.2, -0.3, 0.4, *wrist]),
        ("robots/agebot-2scara.yaml", [0.1, 0.5963816003377561, 1.8591631724106303, 0.4, *wrist]),
    ):
        whole = agebot.Robot.from_path(robot_path).part("all")
        assert whole.kind == "robot" and whole.name == "all"
        n = len(whole.actuated_names)
        assert n == len(q)
        at_q = whole.evaluate(q=q)
        x = at_q["x"].tolist()
        xd = [0.02 * (k + 1) * (-1) ** k for k in range(len(x))]
        tau = [1.0 + 0.5 * k for k in range(n)]
        for kwargs, flags in [
            (dict(q=q), ["--q", csv(q)]),
            (dict(x=x, xd=xd), ["--x", csv(x), "--xd", csv(xd)]),
            (dict(x=x, xd=xd, tau=tau), ["--x", csv(x), "--xd", csv(xd), "--tau", csv(tau)]),
        ]:
            where = f"{robot_path} all {flags}"
            want = cli_json([robot_path, "--part", "all", *flags])
            assert "mass_matrix" in want and "parts" in want, where
            values += assert_same(whole.evaluate(**kwargs), want, where)
            requests += 1
    assert requests == 6 and values >= 500, (requests, values)
    with pytest.raises(agebot.ModelError, match="--qd does not apply to --part all"):
        whole.evaluate(q=q, qd=q)
