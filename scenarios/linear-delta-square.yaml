# A travel move of robots/linear-delta.yaml like a printer's: a 200 mm square 100 mm above
# the build plate, back to its first corner, at a printer's travel limits (0.3 m/s, 3 m/s²).
name: linear-delta-square
description: >
  The linear Delta's effector around a 200 mm square 100 mm above the build plate, 3 m/s² and
  0.3 m/s.
part: delta
sample_rate: 1000    # Hz
limits: {velocity: 0.3, acceleration: 3}
points:
  - {name: a, at: [-0.10, -0.10, -0.90]}
  - {name: b, at: [0.10, -0.10, -0.90]}
  - {name: c, at: [0.10, 0.10, -0.90]}
  - {name: d, at: [-0.10, 0.10, -0.90]}
  - {name: a-again, at: [-0.10, -0.10, -0.90]}
