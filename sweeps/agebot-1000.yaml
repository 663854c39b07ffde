# The timing check of issue 20: 1,000 variants of the standard AGEBOT on the paper's two
# scenarios (the arm's path A-B-C-D and the wrist's three rotations, the whole robot each
# time), the arm's two link lengths drawn by a Latin hypercube at and above the paper's (shorter
# links cannot reach the arm scenario's point C), the
# links' masses and centres of gravity tied to their lengths as in agebot-arm-lengths.yaml.
# docs/benchmarks.md gives its time and the command; no test or CI job runs it (a test only
# checks that it loads and has 1,000 designs: tests/sweep_benchmark_file.rs).
robot: ../robots/agebot.yaml
scenarios: [../scenarios/agebot-arm.yaml, ../scenarios/agebot-wrist.yaml]
payload: 5
parameters:
  - name: L2
    path: serial.arm.joints.theta1.a
    range: [0.68, 0.76]
    tied:
      - {path: serial.arm.joints.theta1.link.mass, per_unit: 158.2}    # kg/m: 106 kg / 0.67 m
      - {path: "serial.arm.joints.theta1.link.cg[0]", per_unit: -0.28976}  # -0.19414 m / 0.67 m
  - name: L3
    path: serial.arm.joints.theta2.a
    range: [0.45, 0.50]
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
sampler: {method: latin_hypercube, samples: 1000, seed: 1}
