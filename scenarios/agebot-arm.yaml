# The paper's arm scenario (§III-A): a line motion of the end effector X_S = [x, y, z, phi]
# among the points A–F, stopping at each, with a bang-bang acceleration profile limited to 1 for
# the acceleration and 1 for the velocity in the task's mixed units (the paper's footnote 5:
# m and rad together; the limits apply to the path length in these coordinates).
#
# The paper does not give A–F; these are chosen inside the arm's workspace so that every joint
# moves: z (the carriage d1) from 0 to 1 m and back, the wrist centre x–y over the reachable
# annulus in front of the shoulder, phi from 17° to 120°. They were derived from joint
# configurations on the IGM branch sin(theta2) >= 0 and rounded; every segment stays reachable
# and away from the stretched-elbow singularity (the simulation reports it otherwise).
name: agebot-arm
description: >
  The paper's §III-A motion of the AGEBOT arm: line motion among A–F, bang-bang, limits 1 and 1.
part: arm
sample_rate: 1000    # Hz
limits: {velocity: 1, acceleration: 1}
elbow: positive
points:
  #        x [m]   y [m]  z [m]  phi
  - {name: A, at: [-0.12, 1.98, 0.00, 17deg]}
  - {name: B, at: [-0.80, 1.78, 0.40, 50deg]}
  - {name: C, at: [-1.03, 1.85, 0.80, 30deg]}
  - {name: D, at: [-1.50, 0.30, 1.00, 120deg]}
  - {name: E, at: [-1.40, 0.92, 0.50, 85deg]}
  - {name: F, at: [-0.24, 2.05, 0.00, 23deg]}
