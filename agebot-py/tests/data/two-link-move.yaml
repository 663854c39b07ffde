# A short move of two-link.yaml (about 130 samples), so that a sweep of it is quick.
name: two-link-move
part: arm
sample_rate: 200
limits: {velocity: 1, acceleration: 2}
points:
  - {name: A, at: [0.6, 0.3]}
  - {name: B, at: [0.2, 0.6]}
