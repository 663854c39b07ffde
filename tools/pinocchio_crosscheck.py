#!/usr/bin/env python3
"""Cross-check `agebot eval --json` for the AGEBOT arm against Pinocchio.

Pinocchio (pip install pin) is an independent rigid-body library. The arm is built here from
the paper's parameter table (docs/agebot.md), not from robots/agebot.yaml, so that neither
our parser nor our interpreter feeds the reference. Run by hand; the tests do not need it:

    cargo build --release && python3 tools/pinocchio_crosscheck.py [--samples 200]

Prints the largest absolute and relative differences of pose, Jacobian, Jacobian derivative,
gravity, potential energy and inverse dynamics (Pinocchio's RNEA) over random (q, qd, qdd).
"""
import argparse, json, subprocess, sys
import numpy as np
import pinocchio as pin

L = [0.26, 0.67, 0.44, 0.84]
MASS = [282.0, 106.0, 52.0, 84.0]
CG = [(-0.13, 0, 0), (-0.19414, 0.000097, 0.092685), (-0.13227, 0.000010, 0.057912), (-0.51987, 0.003837, 0.016341)]
INERTIA = [np.zeros((3, 3)),
           np.array([[3.80, 0.002, -2.67], [0.002, 11.5, 0.004], [-2.67, 0.004, 8.06]]),
           np.array([[0.63, 0.001, -0.53], [0.001, 2.11, -0.007], [-0.53, -0.007, 1.77]]),
           np.array([[0.99, 0.16, 0.39], [0.16, 10.5, 0.0], [0.39, 0.0, 10.4]])]
PAYLOAD = 15.0


def dh_fixed(theta, d, a, alpha):
    """Rz(theta) Tz(d) Tx(a) Rx(alpha) as an SE3."""
    rz = pin.SE3(pin.utils.rotate('z', theta), np.zeros(3))
    tz = pin.SE3(np.eye(3), np.array([0, 0, d]))
    tx = pin.SE3(np.eye(3), np.array([a, 0, 0]))
    rx = pin.SE3(pin.utils.rotate('x', alpha), np.zeros(3))
    return rz * tz * tx * rx


def build():
    model = pin.Model()
    model.gravity.linear = np.array([0.0, -9.81, 0.0])
    parent, placement = 0, pin.SE3.Identity()
    # (joint type, fixed theta) of the DH table; the variable's motion is about/along local z.
    rows = [(pin.JointModelPZ(), np.pi / 2), (pin.JointModelRZ(), 0.0), (pin.JointModelRZ(), 0.0), (pin.JointModelRZ(), 0.0)]
    for i, (joint, theta) in enumerate(rows):
        jid = model.addJoint(parent, joint, placement, f"j{i + 1}")
        link = dh_fixed(theta, 0.0, L[i], 0.0)  # joint frame -> F_i
        body = pin.Inertia(MASS[i], np.array(CG[i]), INERTIA[i]).se3Action(link)
        if i == 3:
            body = body + pin.Inertia(PAYLOAD, np.zeros(3), np.zeros((3, 3))).se3Action(link)
        model.appendBodyToJoint(jid, body, pin.SE3.Identity())
        parent, placement = jid, link
    flange = model.addFrame(pin.Frame("flange", parent, placement, pin.FrameType.OP_FRAME))
    return model, flange


def agebot(binary, q, qd, qdd):
    values = lambda v: ",".join(repr(float(x)) for x in v)
    out = subprocess.run([binary, "eval", "robots/agebot.yaml", "--part", "arm",
                          "--q=" + values(q), "--qd=" + values(qd), "--qdd=" + values(qdd), "--json"],
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--agebot", default="target/release/agebot", help="the agebot binary")
    args = parser.parse_args()
    model, flange = build()
    data = model.createData()
    rng = np.random.default_rng(0)
    worst = {}
    for _ in range(args.samples):
        q = rng.uniform(-3, 3, 4)
        qd = rng.uniform(-2, 2, 4)
        qdd = rng.uniform(-3, 3, 4)
        ours = agebot(args.agebot, q, qd, qdd)
        pin.computeJointJacobians(model, data, q)
        pin.computeJointJacobiansTimeVariation(model, data, q, qd)
        pin.updateFramePlacements(model, data)
        ref = {
            "pose": data.oMf[flange].homogeneous,
            "jacobian": pin.getFrameJacobian(model, data, flange, pin.LOCAL_WORLD_ALIGNED),
            "jacobian_dot": pin.getFrameJacobianTimeVariation(model, data, flange, pin.LOCAL_WORLD_ALIGNED),
            "gravity": pin.computeGeneralizedGravity(model, data, q),
            "potential_energy": np.array([pin.computePotentialEnergy(model, data, q)]),
            "inverse_dynamics": pin.rnea(model, data, q, qd, qdd).copy(),
        }
        for key, value in ref.items():
            mine = np.atleast_1d(np.array(ours[key], dtype=float))
            err = np.abs(mine - value).max()
            rel = err / max(np.abs(value).max(), 1e-300)
            a, r = worst.get(key, (0.0, 0.0))
            worst[key] = (max(a, err), max(r, rel))
    print(f"agebot vs Pinocchio {pin.__version__}, AGEBOT arm, {args.samples} random (q, qd, qdd):")
    for key, (a, r) in worst.items():
        print(f"  {key:17s} max abs diff {a:.3e}   max rel diff {r:.3e}")
    return 0 if all(r < 1e-9 for _, r in worst.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
