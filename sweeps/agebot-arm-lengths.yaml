# The standard AGEBOT arm's upper arm (L2, joint theta1's `a`) and forearm (L3, theta2's `a`)
# over a 3 x 3 grid, each link's mass and centre of gravity scaled with its length as in the
# bundled design (106 kg over 0.67 m, 52 kg over 0.44 m; centres of gravity at the same
# fraction of the length), along the paper's arm motion. docs/sweep-format.md explains the
# fields; `agebot sweep sweeps/agebot-arm-lengths.yaml` runs it.
robot: ../robots/agebot.yaml
scenarios: [../scenarios/agebot-arm.yaml]
payload: 5
parameters:
  - name: L2
    path: serial.arm.joints.theta1.a
    range: [0.60, 0.74]
    steps: 3
    tied:
      - {path: serial.arm.joints.theta1.link.mass, per_unit: 158.2}    # kg/m: 106 kg / 0.67 m
      - {path: "serial.arm.joints.theta1.link.cg[0]", per_unit: -0.28976}  # -0.19414 m / 0.67 m
  - name: L3
    path: serial.arm.joints.theta2.a
    range: [0.40, 0.48]
    steps: 3
    tied:
      - {path: serial.arm.joints.theta2.link.mass, per_unit: 118.18}   # 52 kg / 0.44 m
      - {path: "serial.arm.joints.theta2.link.cg[0]", per_unit: -0.30061}  # -0.13227 m / 0.44 m
objectives:
  - moving_mass
  - peak_static.arm.theta1
  - peak_total.arm.theta1
  - condition_max
constraints:
  - {objective: peak_static.arm.theta1, max: 1750}   # N m: a gearbox rating, say
