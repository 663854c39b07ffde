# The paper's wrist scenario (§III-B): gamma constant, alpha and beta changing so that the
# platform's z axis aligns step by step with three direction vectors, with a bang-bang profile
# limited to 1 rad/s² and 1 rad/s (on the path length in (alpha, beta, gamma)).
#
# The paper does not give the directions; these three tilt z_e by 15°, 12° and 10° towards
# azimuths 0°, 120° and 240° (about the wrist's three legs), within its range with the
# platform twist of 60° (AGEBOT.md), and the motion ends back upright.
name: agebot-wrist
description: >
  The paper's §III-B motion of the AGEBOT wrist: z_e aligned in turn with three directions,
  gamma = 0, bang-bang, 1 rad/s² and 1 rad/s.
part: wrist
sample_rate: 1000    # Hz
limits: {velocity: 1, acceleration: 1}
directions:
  start: [0, 0, 0]
  gamma: 0
  vectors:
    # (sin 15°, 0, cos 15°)
    - {name: d1, z: [0.258819, 0, 0.965926]}
    # tilt 12° towards azimuth 120°: (sin 12° cos 120°, sin 12° sin 120°, cos 12°)
    - {name: d2, z: [-0.103956, 0.180057, 0.978148]}
    # tilt 10° towards azimuth 240°
    - {name: d3, z: [-0.086824, -0.150384, 0.984808]}
    - {name: up, z: [0, 0, 1]}
