#!/usr/bin/env python3
"""Plots the static and total actuator forces of the AGEBOT wrist along a motion.

The platform turns from upright to (alpha, beta) = (0.25, -0.15) rad and back, each leg of the
motion a rest-to-rest quintic over 1 s, sampled at 200 Hz. At each sample `evaluate` gives the
static forces (`gravity`: what holds the part still at that pose) and the total ones
(`inverse_dynamics`: what moves it along x, xd, xdd, gravity included), per actuator.

This script samples the motion itself and evaluates each sample, which is what a simulation of
a prescribed motion does; for a scenario file, `robot.simulate(path)` returns the same columns
as `agebot simulate`'s CSV.

    python agebot-py/examples/plot_forces.py [--out forces.png]    # from the repository's root
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import agebot


def quintic(t, duration):
    """The rest-to-rest quintic s(t) in [0, 1] and its first two time derivatives."""
    u = np.clip(t / duration, 0.0, 1.0)
    s = 10 * u**3 - 15 * u**4 + 6 * u**5
    sd = (30 * u**2 - 60 * u**3 + 30 * u**4) / duration
    sdd = (60 * u - 180 * u**2 + 120 * u**3) / duration**2
    return s, sd, sdd


def motion(x0, x1, duration, rate):
    """Samples (t, x, xd, xdd) of the motion x0 -> x1 -> x0."""
    x0, x1 = np.asarray(x0, float), np.asarray(x1, float)
    for leg, (a, b) in enumerate([(x0, x1), (x1, x0)]):
        for t in np.arange(0.0, duration, 1.0 / rate):
            s, sd, sdd = quintic(t, duration)
            yield leg * duration + t, a + s * (b - a), sd * (b - a), sdd * (b - a)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="robots/agebot.yaml")
    parser.add_argument("--part", default="wrist")
    parser.add_argument("--out", default="target/agebot-out/wrist-forces.png")
    args = parser.parse_args()

    wrist = agebot.Robot.from_path(args.robot).part(args.part)
    times, static, total = [], [], []
    for t, x, xd, xdd in motion([0.0, 0.0, 0.0], [0.25, -0.15, 0.0], duration=1.0, rate=200):
        e = wrist.evaluate(x=x, xd=xd, xdd=xdd)
        times.append(t)
        static.append(e["gravity"])
        total.append(e["inverse_dynamics"])
    static, total = np.array(static), np.array(total)

    fig, axes = plt.subplots(len(wrist.actuated_names), 1, sharex=True, figsize=(7, 6))
    for k, (ax, name) in enumerate(zip(np.atleast_1d(axes), wrist.actuated_names)):
        ax.plot(times, static[:, k], label="static (gravity)")
        ax.plot(times, total[:, k], label="total (inverse dynamics)")
        ax.set_ylabel(f"{name} (N)")
        ax.grid(True, alpha=0.3)
    np.atleast_1d(axes)[0].legend(loc="best")
    np.atleast_1d(axes)[-1].set_xlabel("t (s)")
    fig.suptitle(f"{args.robot} part {args.part}: actuator forces along the motion")
    fig.tight_layout()
    import os

    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"{len(times)} samples; peak |total - static| = {np.abs(total - static).max():.4g} N -> {args.out}")


if __name__ == "__main__":
    main()
