# A hexaglide: a 6-P U S spatial parallel platform whose six actuated sliders run on parallel
# horizontal rails (the architecture of the ETH Zurich Hexaglide machine tool: M. Honegger,
# A. Codourey, E. Burdet, "Adaptive control of the Hexaglide, a 6 dof parallel manipulator",
# IEEE ICRA 1997). Each leg is the AGEBOT wrist's chain: a slider, a universal joint, a rod of
# fixed length to a spherical joint on the platform (closed-form IGM of the paper's eq. 11),
# here with the slider axis along x of the base frame. The platform moves in all six
# coordinates X = [x, y, z, alpha, beta, gamma] (`motion: spatial`).
# The dimensions are not the ETH machine's drawings: they are of its size (rods 0.60 m,
# platform circle 0.15 m, rails 0.8 m apart) and chosen for a well-conditioned home pose (the
# condition number of (J_e^b)^-1 there is about 15): six rails at y = -0.40 ... 0.40, the
# platform points at -75, -55, 140, -140, 55, 75 degrees, the sliders alternately behind and
# ahead of their points. Masses are typical of such machines: 3 kg carriages (linear-motor
# sliders), 1.2 kg rods, a 12 kg platform with a spindle bracket below it.
# Base frame F_b: z up, the rails along x in the plane z = 0.
name: hexaglide
description: >
  6-PUS hexaglide (six sliders on parallel rails, constant-length rods) with a spatial
  platform; an example of a 6-DoF parallel part.
parallel:
  - name: platform
    gravity: [0, 0, -9.81]
    platform:
      motion: spatial
      # The platform origin 0.40 m above the rails, level.
      home: [0, 0, 0.40, 0, 0, 0]
      # A 0.18 m disc, 0.03 m thick, with its centre of gravity 0.03 m below F_e (the bracket).
      body:
        mass: 12.0
        cg: [0, 0, -0.03]
        inertia: [[0.0981, 0, 0], [0, 0.0981, 0], [0, 0, 0.1944]]
    chains:
      # Each leg's base frame F_i0 turns z onto the rail (x_b): `rotation: [0, 90deg, 0]`;
      # B_i is the rail's origin. `branch: below` puts the slider behind its platform point
      # (smaller x), `above` ahead of it. The rods: 1.2 kg, centre of gravity at their middle.
      - name: leg1
        base: [0, -0.4, 0]
        rotation: [0, 90deg, 0]
        attach: [0.038823, -0.144889, 0]          # -75° on the platform circle
        actuated: [s]
        joints:
          - {name: s, type: prismatic, link: {mass: 3.0, inertia: [[5e-3, 0, 0], [0, 5e-3, 0], [0, 0, 5e-3]]}}
          - {name: u1, type: revolute, alpha: 90deg}
          - {name: u2, type: revolute, a: 0.60, link: {mass: 1.2, cg: [-0.30, 0, 0], inertia: [[1e-4, 0, 0], [0, 0.036, 0], [0, 0, 0.036]]}}
        igm: {method: prismatic_distance, branch: above, passive: positive}
      - name: leg2
        base: [0, -0.34, 0]
        rotation: [0, 90deg, 0]
        attach: [0.086036, -0.122873, 0]          # -55° on the platform circle
        actuated: [s]
        joints:
          - {name: s, type: prismatic, link: {mass: 3.0, inertia: [[5e-3, 0, 0], [0, 5e-3, 0], [0, 0, 5e-3]]}}
          - {name: u1, type: revolute, alpha: 90deg}
          - {name: u2, type: revolute, a: 0.60, link: {mass: 1.2, cg: [-0.30, 0, 0], inertia: [[1e-4, 0, 0], [0, 0.036, 0], [0, 0, 0.036]]}}
        igm: {method: prismatic_distance, branch: below, passive: positive}
      - name: leg3
        base: [0, -0.03, 0]
        rotation: [0, 90deg, 0]
        attach: [-0.114907, 0.096418, 0]          # 140° on the platform circle
        actuated: [s]
        joints:
          - {name: s, type: prismatic, link: {mass: 3.0, inertia: [[5e-3, 0, 0], [0, 5e-3, 0], [0, 0, 5e-3]]}}
          - {name: u1, type: revolute, alpha: 90deg}
          - {name: u2, type: revolute, a: 0.60, link: {mass: 1.2, cg: [-0.30, 0, 0], inertia: [[1e-4, 0, 0], [0, 0.036, 0], [0, 0, 0.036]]}}
        igm: {method: prismatic_distance, branch: below, passive: positive}
      - name: leg4
        base: [0, 0.03, 0]
        rotation: [0, 90deg, 0]
        attach: [-0.114907, -0.096418, 0]          # -140° on the platform circle
        actuated: [s]
        joints:
          - {name: s, type: prismatic, link: {mass: 3.0, inertia: [[5e-3, 0, 0], [0, 5e-3, 0], [0, 0, 5e-3]]}}
          - {name: u1, type: revolute, alpha: 90deg}
          - {name: u2, type: revolute, a: 0.60, link: {mass: 1.2, cg: [-0.30, 0, 0], inertia: [[1e-4, 0, 0], [0, 0.036, 0], [0, 0, 0.036]]}}
        igm: {method: prismatic_distance, branch: above, passive: positive}
      - name: leg5
        base: [0, 0.34, 0]
        rotation: [0, 90deg, 0]
        attach: [0.086036, 0.122873, 0]          # 55° on the platform circle
        actuated: [s]
        joints:
          - {name: s, type: prismatic, link: {mass: 3.0, inertia: [[5e-3, 0, 0], [0, 5e-3, 0], [0, 0, 5e-3]]}}
          - {name: u1, type: revolute, alpha: 90deg}
          - {name: u2, type: revolute, a: 0.60, link: {mass: 1.2, cg: [-0.30, 0, 0], inertia: [[1e-4, 0, 0], [0, 0.036, 0], [0, 0, 0.036]]}}
        igm: {method: prismatic_distance, branch: below, passive: positive}
      - name: leg6
        base: [0, 0.4, 0]
        rotation: [0, 90deg, 0]
        attach: [0.038823, 0.144889, 0]          # 75° on the platform circle
        actuated: [s]
        joints:
          - {name: s, type: prismatic, link: {mass: 3.0, inertia: [[5e-3, 0, 0], [0, 5e-3, 0], [0, 0, 5e-3]]}}
          - {name: u1, type: revolute, alpha: 90deg}
          - {name: u2, type: revolute, a: 0.60, link: {mass: 1.2, cg: [-0.30, 0, 0], inertia: [[1e-4, 0, 0], [0, 0.036, 0], [0, 0, 0.036]]}}
        igm: {method: prismatic_distance, branch: above, passive: positive}
