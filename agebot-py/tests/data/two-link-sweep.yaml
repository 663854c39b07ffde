# 36 designs of the two-link arm (tests/test_distributed_sweep.py): the designs whose links
# are too short for point A (|A| = 0.671 m) fail with their reason, the rest are evaluated and
# a bound on the shoulder's static torque makes some infeasible, so that every kind of row is
# in designs.csv.
robot: two-link.yaml
scenarios: [two-link-move.yaml]
payload: 1
parameters:
  - name: L1
    path: serial.arm.joints.q1.a
    range: [0.25, 0.5]
    steps: 6
    tied:
      - {path: serial.arm.joints.q1.link.mass, per_unit: 4}
      - {path: "serial.arm.joints.q1.link.cg[0]", per_unit: -0.5}
  - name: L2
    path: serial.arm.joints.q2.a
    range: [0.2, 0.45]
    steps: 6
    tied:
      - {path: serial.arm.joints.q2.link.mass, per_unit: 2.5}
      - {path: "serial.arm.joints.q2.link.cg[0]", per_unit: -0.5}
objectives:
  - moving_mass
  - peak_static.arm.q1
  - condition_max
  - payload_ratio
constraints:
  - {objective: peak_static.arm.q1, max: 9}
