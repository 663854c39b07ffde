# AGEBOT: the AGgressive Environment roBOT of Švejda & Goubej, "Innovative design and control of
# robotic manipulator for chemically aggressive environments" (the paper), with every convention
# fixed as in shared/AGEBOT.md (copied into docs/agebot.md):
# - standard (distal) DH: T(i-1 -> i) = Rz(theta) Tz(d) Tx(a) Rx(alpha);
# - SI units; angles in radians unless written with `deg`;
# - g = 9.81 m/s².
name: agebot
description: >
  P R R R serial arm (the paper's SM, parameters of its §III-A) carrying a 3 x P U S parallel
  spherical wrist (the paper's PM). The arm's payload of 15 kg stands for the wrist, as in the
  paper's separate analysis of the two parts.

serial:
  - name: arm
    # Base frame F_0S: y0 points up, z0 is the horizontal linear axis of the carriage.
    gravity: [0, -9.81, 0]
    joints:
      # Joint 1: the carriage, d1 along z0. Its fixed theta of 90° turns F_1 so that the arm
      # points up (+y0) at q = 0. Link 1 is the carriage (282 kg).
      - name: d1
        type: prismatic
        theta: 90deg
        a: 0.26            # L1
        link: {mass: 282, cg: [-0.13, 0, 0]}
      - name: theta1
        type: revolute
        a: 0.67            # L2
        link:
          mass: 106
          cg: [-0.19414, 0.000097, 0.092685]
          inertia: [[3.80, 0.002, -2.67], [0.002, 11.5, 0.004], [-2.67, 0.004, 8.06]]
      - name: theta2
        type: revolute
        a: 0.44            # L3
        link:
          mass: 52
          cg: [-0.13227, 0.000010, 0.057912]
          inertia: [[0.63, 0.001, -0.53], [0.001, 2.11, -0.007], [-0.53, -0.007, 1.77]]
      - name: theta3
        type: revolute
        a: 0.84            # L4
        link:
          mass: 84
          cg: [-0.51987, 0.003837, 0.016341]
          inertia: [[0.99, 0.16, 0.39], [0.16, 10.5, 0.0], [0.39, 0.0, 10.4]]
    # m_e = 15 kg at the origin of F_4 (the wrist, lumped as in the paper).
    payload: {mass: 15, cg: [0, 0, 0]}
    # X_S = [x, y, z, phi] (paper eq. 2); phi is measured from the y0 axis: the flange's
    # rotation about z0 is 90° + phi.
    task:
      - {axis: x}
      - {axis: y}
      - {axis: z}
      - {axis: rz, name: phi, zero: 90deg}
    # Paper eqs. 5–8; `positive` is the branch sin(theta2) >= 0.
    igm: {method: planar_prrr, elbow: positive}
