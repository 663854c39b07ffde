# AGEBOT with the 2SCARA arm: the alternative design of the paper's §IV (Fig. 6). Joints 2 and 3
# of the standard arm (theta1, theta2) are replaced by a planar five-bar whose two actuated
# revolute joints sit on the carriage; its distal links meet in a passive revolute joint P that
# carries the joint-4 drive (theta3) and the last link; the wrist sits on top as before.
# Conventions as robots/agebot.yaml (standard DH, SI units, g = 9.81 m/s²).
#
# The paper gives no numbers for this design. Everything below is derived from the standard
# design (robots/agebot.yaml) by these stated rules:
# 1. Geometry. Both five-bar motors are coaxial, on a post of the carriage 0.1 m behind and
#    0.2 m above the standard shoulder axis; proximal links 0.5 m, distal links 0.45 m, elbows
#    outward (left leg sin(q) > 0, right leg < 0). Chosen by a grid search over base position,
#    link lengths and working mode so that P (the joint-4 axis) reaches every point of
#    scenarios/agebot-arm.yaml with the shortest links that keep, along the whole path, each
#    leg at least 0.11 m from full stretch and the five-bar's condition number about 2.0
#    (2.005 at its worst on the 1 kHz path; sweeps/agebot-2scara.yaml re-derives it). The last link (L4 = 0.84) and the wrist are unchanged.
# 2. Masses. Each standard link (links 2 and 3) is split into a uniform tube and the drive at
#    its distal joint, from its mass and centre of gravity: link 2 = 61.43 kg of tube + the
#    joint-3 drive 44.57 kg; link 3 = 31.26 kg of tube + the joint-4 drive 20.74 kg; the tube
#    mass per length is then (61.43 + 31.26) / (0.67 + 0.44) = 83.51 kg/m, used for every
#    five-bar link. The joint-3 drive (44.57 kg) moves to the carriage, at the motors' axis;
#    the joint-4 drive (20.74 kg) sits at P on the left distal link, as it sat at the end of
#    link 3; each passive revolute joint (the two elbows, P) adds a 2 kg bearing housing at the
#    end of the link before it. Tube inertias: m L²/12 across, m r²/2 along with r = 0.05 m.
# 3. The carriage keeps its 282 kg and its centre of gravity; the theta1 drive, already on it,
#    is not moved (its share of the 282 kg is unknown).
name: agebot-2scara
description: >
  AGEBOT with its planar arm replaced by a 2SCARA five-bar (paper §IV): carriage d1, five-bar
  q1, q2 on the carriage, joint-4 drive theta3 at the five-bar's point P, the 3 x P U S wrist.

serial:
  - name: carriage
    # Base frame F_0 as the standard arm's: y0 up, z0 along the rail.
    gravity: [0, -9.81, 0]
    joints:
      # As the standard arm's joint 1; link 1 = the carriage 282 kg + the joint-3 drive
      # 44.57 kg at the five-bar axis, (0.2, 0.1, 0) in F_1 (F_1: x1 up, y1 = -x0).
      - name: d1
        type: prismatic
        theta: 90deg
        a: 0.26
        link: {mass: 326.571, cg: [-0.084961, 0.013648, 0]}
  - name: forearm
    # Link 4 of the standard arm turned by the joint-4 drive at P. Its base frame is the left
    # distal link's frame (x along that link); alone, it is analysed with that link horizontal.
    gravity: [0, -9.81, 0]
    joints:
      - name: theta3
        type: revolute
        a: 0.84            # L4
        link:
          mass: 84
          cg: [-0.51987, 0.003837, 0.016341]
          inertia: [[0.99, 0.16, 0.39], [0.16, 10.5, 0.0], [0.39, 0.0, 10.4]]
    # The wrist lumped as in the paper, for the part analysed alone.
    payload: {mass: 15, cg: [0, 0, 0]}

parallel:
  - name: scara
    # Base frame F_b at the standard shoulder axis: x along x0, y up, z along the rail.
    gravity: [0, -9.81, 0]
    platform:
      motion: planar
      # P at the arm's home (point A of scenarios/agebot-arm.yaml), relative to the shoulder.
      home: [0.125590, 0.916702]
      # P itself is massless: the joint-4 drive and the housing are on the distal links.
    chains:
      - name: left
        base: [-0.1, 0.2, 0]
        attach: [0, 0, 0]
        actuated: [q1]
        joints:
          - name: q1
            type: revolute
            a: 0.5
            # 41.75 kg of tube + the elbow's 2 kg housing at its end.
            link: {mass: 43.754, cg: [-0.23857, 0, 0], inertia: [[0.0522, 0, 0], [0, 0.9892, 0], [0, 0, 0.9892]]}
          - name: p1
            type: revolute
            a: 0.45
            # 37.58 kg of tube + the joint-4 drive (20.74 kg) at P.
            link: {mass: 58.315, cg: [-0.14499, 0, 0], inertia: [[0.047, 0, 0], [0, 1.3106, 0], [0, 0, 1.3106]]}
        igm: {method: planar_rr, branch: positive}
      - name: right
        base: [-0.1, 0.2, 0]
        attach: [0, 0, 0]
        actuated: [q2]
        joints:
          - name: q2
            type: revolute
            a: 0.5
            link: {mass: 43.754, cg: [-0.23857, 0, 0], inertia: [[0.0522, 0, 0], [0, 0.9892, 0], [0, 0, 0.9892]]}
          - name: p2
            type: revolute
            a: 0.45
            # 37.58 kg of tube + P's 2 kg housing.
            link: {mass: 39.578, cg: [-0.21363, 0, 0], inertia: [[0.047, 0, 0], [0, 0.7303, 0], [0, 0, 0.7303]]}
        igm: {method: planar_rr, branch: negative}

  - name: wrist
    # The standard design's wrist, unchanged (see robots/agebot.yaml for every value).
    gravity: [0, 0, -9.81]
    platform:
      motion: spherical
      centre: [0, 0, 0.278]
      body:
        mass: 5
        cg: [0, 0, 0]
        inertia: [[6.125e-3, 0, 0], [0, 6.125e-3, 0], [0, 0, 1.225e-2]]
    chains:
      - name: leg
        repeat: {count: 3, frames: parallel}
        base: [0.07494006494081343, 0, 0]
        attach: [0.05835856520968738, 0, 0]
        twist: 60deg
        actuated: [l]
        joints:
          - name: l
            type: prismatic
            link:
              mass: 1.5
              cg: [0, 0, 0.08]
              inertia: [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, 1e-3]]
          - {name: theta1, type: revolute, alpha: 90deg}
          - name: theta2
            type: revolute
            a: 0.1465
            link:
              mass: 2
              cg: [-0.07325, 0, 0]
              inertia: [[1e-4, 0, 0], [0, 3.577e-3, 0], [0, 0, 3.577e-3]]
        igm: {method: prismatic_distance, branch: below, passive: positive}

mounts:
  # The five-bar's base frame at the carriage's F_1 (x1 up): turned by -90° about z so that
  # x_b = x0 and y_b = y0.
  - part: scara
    on: carriage.flange
    rpy: [0, 0, -90deg]
  # The joint-4 drive's stator is on the left distal link; theta3 is measured from it.
  - part: forearm
    on: scara.left.p1
  # As on the standard arm's flange.
  - part: wrist
    on: forearm.flange
    rpy: [0, 90deg, 0]
    replaces_payload: true

task:
  # The same X_S = [x, y, z, phi] as the standard arm (eq. 2), measured on the last link's
  # frame in the world, and the wrist's X_P.
  - name: arm
    frame: forearm.flange
    coordinates:
      - {axis: x}
      - {axis: y}
      - {axis: z}
      - {axis: rz, name: phi, zero: 90deg}
    home: [-0.12, 1.98, 0, 17deg]
  - {name: wrist, part: wrist}
