# The industry's standard pick-and-place test cycle for Delta robots (the "Adept cycle"): 25 mm
# up, 305 mm across, 25 mm down, and back the same way, stopping at each corner. Here at the
# bottom of robots/delta.yaml's working cylinder (z = -0.80 m), across its centre along x.
# The limits are of the FlexPicker class (peak plate speeds of about 10 m/s, accelerations of
# about 100 m/s²): the cycle takes 0.35 s under the bang-bang profile.
name: delta-pick-place
description: >
  The standard 25 / 305 / 25 mm pick-and-place cycle of the rotary Delta (there and back),
  bang-bang, 100 m/s² and 10 m/s.
part: delta
sample_rate: 1000    # Hz
limits: {velocity: 10, acceleration: 100}
points:
  - {name: pick, at: [-0.1525, 0, -0.800]}
  - {name: lift, at: [-0.1525, 0, -0.775]}
  - {name: over, at: [0.1525, 0, -0.775]}
  - {name: place, at: [0.1525, 0, -0.800]}
  - {name: lift-back, at: [0.1525, 0, -0.775]}
  - {name: over-back, at: [-0.1525, 0, -0.775]}
  - {name: pick-again, at: [-0.1525, 0, -0.800]}
