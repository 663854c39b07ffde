# A symmetric planar 3-RRR parallel manipulator: three legs, each an actuated revolute joint on
# the base (the motor), a proximal link, a passive revolute elbow and a distal link that meets
# the platform in a passive revolute joint at the platform point D_i. The platform moves in the
# base plane and turns (`motion: planar_rotating`, X = [x, y, phi]: its centre and its turn).
# It is the textbook planar parallel mechanism (Gosselin & Angeles 1988, "The optimum
# kinematic design of a planar three-degree-of-freedom parallel manipulator", ASME J. Mech.
# Trans. Autom. Des. 110; Merlet, "Parallel Robots", 2nd ed., §3.1).
#
# Where the numbers come from. The proportions are those of the symmetric designs studied
# there (base and platform equilateral triangles, equal proximal and distal links): base
# circle 0.30 m, platform circle 0.08 m, proximal and distal links 0.20 m, so that the square
# ±30 mm about the centre is reachable and regular with the platform turned by up to ±0.5 rad
# (about ±29°; tests/backends_agree_parallel.rs reaches every one of 10,000 poses there, and
# the scenario stays inside it). The masses were chosen for aluminium links of a bench-top mechanism: a
# 0.5 kg proximal link (motor hub and tube), a 0.3 kg distal link, slender-rod inertias
# m l² / 12 about their middles; a 0.6 kg triangular plate, I_zz = m r² / 2. The motors' rotor
# inertia is not modelled.
#
# Base frame F_b: the mechanism stands in a vertical plane (x horizontal, y up, gravity -y), so
# the actuators carry the weight and gravity compensation is not zero; chain 1's motor at
# (0.30, 0, 0), the others at 120° and 240°.
name: 3rrr
description: >
  Symmetric planar 3-RRR parallel manipulator (Gosselin & Angeles proportions: base circle
  0.30 m, platform circle 0.08 m, links 0.20 m), in a vertical plane; masses chosen.
parallel:
  - name: platform
    gravity: [0, -9.81, 0]
    platform:
      motion: planar_rotating
      home: [0, 0, 0]
      # 0.6 kg plate, I_zz = 0.6 * 0.08² / 2.
      body: {mass: 0.6, cg: [0, 0, 0], inertia: [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, 1.92e-3]]}
    chains:
      # Copies at 0°, 120°, 240°, each base frame turned with its copy (x radially outwards).
      # Elbows on the positive side (sin theta2 >= 0) in every leg: the symmetric "working mode".
      - name: leg
        repeat: {count: 3, frames: rotated}
        base: [0.30, 0, 0]
        attach: [0.08, 0, 0]
        actuated: [theta]
        joints:
          - name: theta
            type: revolute
            a: 0.20
            # Proximal link, 0.5 kg: cg at its middle (the DH frame sits at its far end).
            link: {mass: 0.5, cg: [-0.10, 0, 0], inertia: [[1e-5, 0, 0], [0, 1.667e-3, 0], [0, 0, 1.667e-3]]}
          - name: elbow
            type: revolute
            a: 0.20
            # Distal link, 0.3 kg.
            link: {mass: 0.3, cg: [-0.10, 0, 0], inertia: [[1e-5, 0, 0], [0, 1e-3, 0], [0, 0, 1e-3]]}
        igm: {method: planar_rr, branch: positive}
