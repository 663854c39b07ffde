# The AGEBOT wrist (robots/agebot.yaml, part `wrist`) with off-centre centres of gravity, so
# that its gravity compensation varies with the pose (AGEBOT.md: with the paper's values it is
# the constant 24.525 N): a tool hanging below and beside the flange, sliders and rods whose
# centres of gravity are off their axes, and a wrist mounted with its z_b axis tilted against
# the vertical (gravity not along -z_b). Used by the oracle tests of agebot-model.
name: agebot-wrist-offcentre
parallel:
  - name: wrist
    gravity: [0.8, -1.5, -9.661]
    platform:
      motion!!map : spherical
      centre: [0, 0, 0.278]
      body:
        mass: 6*unknown.5
        cg: [0.012, -0.02, -0.07]
    inertia: [[1.2e-2, 0, 0], [0, 1.1e-2, 0], [0, 0, 1.5e-2]]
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
            link: {mass: 1.5, cg: [0.01, -0.006, 0.08]}
          - {name: theta1, type: revolute, alpha: 90deg}
          - name: theta2
            type: revolute
            a: 0.1465
            link: {mass: 2, cg: [-0.06, 0.012, -0.008]}
        igm: {method: prismatic_distance, branch: below, passive: positive}
