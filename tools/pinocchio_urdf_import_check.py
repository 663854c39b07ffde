#!/usr/bin/env python3
"""Cross-check `agebot eval FILE.urdf --json` (the URDF import) against Pinocchio.

Pinocchio (pip install pin) reads the same URDF with its own parser; the off-chain joints
(e.g. a gripper's fingers) are locked at zero with `buildReducedModel`, which lumps their
links into the carrier as agebot's import does, by its own code. Run by hand; the tests do
not need it:

    cargo build && python3 tools/pinocchio_urdf_import_check.py robots/ur5.urdf tool0
    python3 tools/pinocchio_urdf_import_check.py panda.urdf panda_hand \
        --lock panda_finger_joint1 panda_finger_joint2

Prints the largest absolute differences of pose, Jacobian (LOCAL_WORLD_ALIGNED: the tip
origin's velocity and the angular velocity, in the root frame), gravity, inverse dynamics
(RNEA) and mass matrix (CRBA) over random (q, qd, qdd).
"""
import argparse, json, subprocess
import numpy as np
import pinocchio as pin

parser = argparse.ArgumentParser()
parser.add_argument("urdf")
parser.add_argument("tip")
parser.add_argument("--lock", nargs="*", default=[])
parser.add_argument("--samples", type=int, default=20)
parser.add_argument("--agebot", default="target/debug/agebot")
args = parser.parse_args()

full = pin.buildModelFromUrdf(args.urdf)
locked = [full.getJointId(n) for n in args.lock]
model = pin.buildReducedModel(full, locked, pin.neutral(full)) if locked else full
data = model.createData()
frame = model.getFrameId(args.tip)
rng = np.random.default_rng(3)
worst = {}
numbers = lambda v: ",".join(repr(float(x)) for x in v)
for _ in range(args.samples):
    q, qd, qdd = (rng.uniform(-2.5, 2.5, model.nq), rng.uniform(-2, 2, model.nq),
                  rng.uniform(-3, 3, model.nq))
    out = json.loads(subprocess.run(
        [args.agebot, "eval", args.urdf, "--tip", args.tip, "--q", numbers(q), "--qd", numbers(qd),
         "--qdd", numbers(qdd), "--json"], capture_output=True, text=True, check=True).stdout)
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    mass = pin.crba(model, data, q)
    mass = np.triu(mass) + np.triu(mass, 1).T
    reference = {
        "pose": data.oMf[frame].homogeneous,
        "jacobian": pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL_WORLD_ALIGNED),
        "gravity": pin.computeGeneralizedGravity(model, data, q),
        "inverse_dynamics": pin.rnea(model, data, q, qd, qdd),
        "mass_matrix": mass,
    }
    for key, value in reference.items():
        worst[key] = max(worst.get(key, 0.0), float(np.max(np.abs(np.array(out[key]) - value))))
print(f"{args.urdf} to {args.tip}: {model.nq} joints, {args.samples} random states")
for key, value in worst.items():
    print(f"  {key:17} largest |agebot - pinocchio| = {value:.3e}")
