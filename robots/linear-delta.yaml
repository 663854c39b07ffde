# A linear Delta robot, the kinematics of a Delta 3D printer (the RepRap Rostock / Kossel
# family): three carriages run on vertical rails, each carrying a parallelogram (two rods with
# ball joints) down to the effector, which the parallelograms keep level, so it only
# translates (`motion: translational`, X = [x, y, z] of the nozzle plate centre).
#
# Model of an arm: the actuated prismatic joint (the carriage on its rail), then a universal
# joint at the carriage (two passive revolutes whose axes meet: the first horizontal along the
# carriage's rod bar, the second across it) and the rod, 0.25 m, to the effector point D_i.
# Closed-form chain IGM: the P U S leg of the paper's eq. 11 (`prismatic_distance`), with the
# carriage above its effector point (`branch: above`).
#
# Where the numbers come from: the size of a Kossel-class printer (the Kossel's diagonal rods
# are 0.215 to 0.29 m long), chosen, not a product's drawing: rails on a 0.18 m circle, the
# effector's ball joints on a 0.04 m circle (a "delta radius" of 0.14 m), rods 0.25 m, a
# build plate 0.20 m across at z = 0. Masses: carriages with their wheels 0.12 kg, a rod pair
# of carbon tubes 2 x 0.01 kg, an effector with its hot end 0.15 kg.
# Base frame F_b: z up, the build plate at z = 0, rail 1 at (0.18, 0, 0).
name: linear-delta
description: >
  Linear Delta robot (three carriages on vertical rails, parallelogram rods, a translating
  effector): the kinematics of a Delta 3D printer, Kossel-class dimensions.
parallel:
  - name: delta
    gravity: [0, 0, -9.81]
    platform:
      motion: translational
      # The effector 0.10 m above the build plate, on the axis.
      home: [0, 0, 0.10]
      body: {mass: 0.15, cg: [0, 0, 0], inertia: [[1.0e-4, 0, 0], [0, 1.0e-4, 0], [0, 0, 1.5e-4]]}
    chains:
      - name: rail
        # Copies at 0°, 120°, 240°, each base frame turned with its copy (x radially
        # outwards, z up along the rail).
        repeat: {count: 3, frames: rotated}
        base: [0.18, 0, 0]
        attach: [0.04, 0, 0]
        actuated: [carriage]
        joints:
          # The carriage: its height on the rail (m). `alpha: 90deg` turns the universal
          # joint's first axis horizontal, tangent to the rail circle (the rod bar).
          - name: carriage
            type: prismatic
            alpha: 90deg
            link: {mass: 0.12, cg: [0, 0, 0], inertia: [[5e-5, 0, 0], [0, 5e-5, 0], [0, 0, 5e-5]]}
          # The universal joint at the carriage.
          - {name: rod1, type: revolute, alpha: 90deg}
          # The rod pair, 0.25 m (2 x 0.01 kg at the middle, slender-rod inertia).
          - name: rod2
            type: revolute
            a: 0.25
            link: {mass: 0.02, cg: [-0.125, 0, 0], inertia: [[1.0e-8, 0, 0], [0, 1.04e-4, 0], [0, 0, 1.04e-4]]}
        igm: {method: prismatic_distance, branch: above, passive: positive}
