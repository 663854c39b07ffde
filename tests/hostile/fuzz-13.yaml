# A 3-RUS spherical wrist: a second parallel mechanism, described only here, that runs through
# the same interpreter and oracle tests as the AGEBOT wrist (agebot-model/tests/parallel_*.rs).
# Three cranks turn about horizontal axes tangent to the base circle (revolute actuators), each
# drives a rod through a universal joint, and the rods meet the platform in spherical joints;
# the platform turns about a passive spherical joint at O_e. Its chain IGM has no closed form
# here: it is solved numerically from a seed that selects the crank-up branch.
# Dimensions (m): base radius 0.10, crank 0.05, rod 0.13, platform radius 0.06, centre height
# 0.12, platform points turned by 30°.
name: rus-wrist
description: 3-RUS spherical wrist with tangential crank axes; an example of a parallel part that is not AGEBOT's.
par&allel:
  - name: wrist
    gravity: [0, 0, -9.81]
    platform:
      motion: spherical
      centre: [0, 0, 0.12]
      body:
        mass: 2.0
        cg: [0.005, 0, -0.03]
        inertia: [[2e-3, 0, 0], [0, 2e-3, 0], [0, 0, 3.6e-3]]
    chains:
      - name: arm
        # Copies at 0°, 120°, 240°, each base frame turned with its copy: x radial, and
        # `rotation` turns z (the crank axis) onto the tangent, y downwards.
        repeat: {count: 3, frames: rotated}
        base: [0.10, 0, 0]
        rotation: [-90deg, 0, 0]
        attach: [0.06, 0, 0]
        twist: 30deg
        actuated: [crank]
        joints:
          # The crank: 0.05 m, radial outwards at crank = 0, upwards at -90°.
          - name: crank
            type: revolute
            a: 0.05
            link: {mass: 0.4, cg: [-0.025, 0, 0], inertia: [[2e-5, 0, 0], [0, 1e-4, 0], [0, 0, 1e-4]]}
          # The universal joint at the crank tip (first axis parallel to the crank axis).
          - {name: u1, type: revolute, alpha: 90deg}
          # The rod, 0.13 m.
          - name: u2
            type: revolute
            a: 0.13
            link: {mass: 0.3, cg: [-0.065, 0, 0], inertia: [[1e-5, 0, 0], [0, 4.3e-4, 0], [0, 0, 4.3e-4]]}
        igm: {method: numeric, seed: [-35deg, -100deg, 15deg]}
