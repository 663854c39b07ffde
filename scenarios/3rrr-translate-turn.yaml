# robots/3rrr.yaml's platform moved across and turned at once: from home 30 mm right while
# turning 20° counter-clockwise, then 50 mm left and 30 mm up while turning 40° back (to -20°),
# then home, stopping at each point. The coordinates mix metres and radians, so do the limits
# (docs/scenario-format.md): 0.3 m/s or rad/s and 3 m/s² or rad/s² along the path, which
# the turn dominates. The path stays clear of the concurrent-links singularity (|phi| about
# 40° at the centre, tests/planar_rotating.rs).
name: 3rrr-translate-turn
description: >
  The 3-RRR platform translated and turned at once: 30 mm right and +20°, 50 mm left, 30 mm up
  and -20°, back home; bang-bang, 3 m/s² (rad/s²) and 0.3 m/s (rad/s).
part: platform
sample_rate: 1000    # Hz
limits: {velocity: 0.3, acceleration: 3}
points:
  - {name: home, at: [0, 0, 0]}
  - {name: right-turned, at: [0.03, 0, 20deg]}
  - {name: left-up-turned-back, at: [-0.02, 0.03, -20deg]}
  - {name: home-again, at: [0, 0, 0]}
