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

parallel:
  - name: wrist
    # The paper's PM (§I-B, §III-B), conventions of AGEBOT.md "Parallel part": 3 x P U S,
    # base frame F_b with z up, origin in the centre of the base triangle.
    gravity: [0, 0, -9.81]
    platform:
      # X_P = [alpha, beta, gamma], R_e^b = Rx(alpha) Ry(beta) Rz(gamma), about the passive
      # spherical joint O_e = (0, 0, v), v = 0.278.
      motion: spherical
      centre: [0, 0, 0.278]
      # m_e = 5 kg at the origin of F_e; a disc of radius 0.07 in the x_e-y_e plane.
      body:
        mass: 5
        cg: [0, 0, 0]
        inertia: [[6.125e-3, 0, 0], [0, 6.125e-3, 0], [0, 0, 1.225e-2]]
    chains:
      # Chains i = 1..3 (`leg1`..`leg3`) at psi_i = 0°, 120°, 240°; their base frames F_i0 keep
      # the axes of F_b (the paper's R_e^i0 = R_e^b).
      - name: leg
        repeat: {count: 3, frames: parallel}
        base: [0.07494006494081343, 0, 0]     # B_1 = (a1 / sqrt3, 0, 0), a1 = 0.1298
        attach: [0.05835856520968738, 0, 0]   # (a2 / sqrt3, 0, 0), a2 = 0.10108, then the twist
        # The platform triangle is turned by 60° against the base triangle (AGEBOT.md: the
        # reconstruction that makes the home pose regular).
        twist: 60deg
        actuated: [l]
        joints:
          # l_i1: the vertical slider (1.5 kg, centre of gravity 0.08 above its joint).
          - name: l
            type: prismatic
            link:
              mass: 1.5
              cg: [0, 0, 0.08]
              inertia: [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, 1e-3]]
          # theta_i1, theta_i2: the universal joint C_i (its cross is massless).
          - {name: theta1, type: revolute, alpha: 90deg}
          # The rod C_i D_i, l = 0.1465 (2 kg, centre of gravity at its middle).
          - name: theta2
            type: revolute
            a: 0.1465
            link:
              mass: 2
              cg: [-0.07325, 0, 0]
              inertia: [[1e-4, 0, 0], [0, 3.577e-3, 0], [0, 0, 3.577e-3]]
        # Eq. 11 with the slider below its platform point; eq. 22 with c_i2 >= 0.
        igm: {method: prismatic_distance, branch: below, passive: positive}

# The whole robot (docs/robot-format.md, "Composition"). The wrist's base frame F_b sits at the
# arm's flange F_4 with z_b along the last link x_4 (the wrist stands upright at phi = 0) and
# x_b along -z_0: Ry(90°). Analysed alone, each part is the paper's (the arm with its 15 kg
# payload for the wrist, the wrist upright with its own gravity). In the whole robot the
# wrist's real, configuration-dependent weight replaces the payload and the wrist feels
# gravity turned by the arm's pose.
mounts:
  - part: wrist
    on: arm.flange
    rpy: [0, 90deg, 0]
    replaces_payload: true

# The whole robot's task: the arm's X_S (eq. 2) and the wrist's X_P. `home` is where a group
# rests while the other moves (the arm at point A of scenarios/agebot-arm.yaml).
task:
  - {name: arm, part: arm, home: [-0.12, 1.98, 0, 17deg]}
  - {name: wrist, part: wrist}
