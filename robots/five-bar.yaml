# A planar five-bar (the "2SCARA" pattern of the paper's §IV, with illustrative dimensions):
# two actuated revolute joints on a common base drive two R R chains that meet in a passive
# revolute joint at the platform point P = (x, y). It is a parallel part with a planar
# platform, solved by the closed-form R R chain IGM, and runs through the same oracle tests as
# the AGEBOT wrist (agebot-model/tests/parallel_*.rs). The base plane is vertical: y up.
name: five-bar
description: Planar five-bar with a point platform; an example of a planar parallel part.
parallel:
  - name: five_bar
    gravity: [0, -9.81, 0]
    platform:
      motion: planar
      home: [0.02, 0.38]
      # A 2 kg motor at the platform joint.
      body: {mass: 2.0}
    chains:
      # Left leg: motor at (-0.1, 0), elbow out to the left (sin(theta2) < 0).
      - name: left
        base: [-0.1, 0, 0]
        attach: [0, 0, 0]
        actuated: [q1]
        joints:
          - name: q1
            type: revolute
            a: 0.25
            link: {mass: 1.2, cg: [-0.12, 0.01, 0], inertia: [[1e-4, 0, 0], [0, 6e-3, 0], [0, 0, 6e-3]]}
          - name: p1
            type: revolute
            a: 0.3
            link: {mass: 0.8, cg: [-0.15, -0.005, 0], inertia: [[1e-4, 0, 0], [0, 6e-3, 0], [0, 0, 6e-3]]}
        igm: {method: planar_rr, branch: negative}
      # Right leg: motor at (0.1, 0), elbow out to the right (sin(theta2) > 0).
      - name: right
        base: [0.1, 0, 0]
        attach: [0, 0, 0]
        actuated: [q2]
        joints:
          - name: q2
            type: revolute
            a: 0.25
            link: {mass: 1.2, cg: [-0.12, -0.01, 0], inertia: [[1e-4, 0, 0], [0, 6e-3, 0], [0, 0, 6e-3]]}
          - name: p2
            type: revolute
            a: 0.3
            link: {mass: 0.8, cg: [-0.15, 0.005, 0], inertia: [[1e-4, 0, 0], [0, 6e-3, 0], [0, 0, 6e-3]]}
        igm: {method: planar_rr, branch: positive}
