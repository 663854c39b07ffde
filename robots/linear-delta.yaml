# A linear Delta robot, the kinematics of a Delta 3D printer (the RepRap Rostock / Kossel
# family): three carriages run on vertical rails, each carrying a parallelogram (two rods with
# ball joints) down to the effector, which the parallelograms keep level, so it only
# translates (`motion: translational`, X = [x, y, z] of the effector centre).
#
# Model of an arm: the actuated prismatic joint (the carriage's height on its rail), then a
# universal joint at the carriage (two passive revolutes whose axes meet: the first horizontal
# along the carriage's rod bar, the second across it) and the rod, 0.70 m, to the effector
# point D_i. Closed-form chain IGM: the P U S leg of the paper's eq. 11 (`prismatic_distance`),
# the carriage above its effector point (`branch: above`).
#
# Where the numbers come from: chosen, not a product's drawing. A desktop Kossel has rods of
# 0.215 to 0.29 m over a build plate about 0.2 m across; this one is a large-format printer's
# size so that it runs the same 305 mm pick-and-place cycle as robots/delta.yaml
# (scenarios/delta-pick-place.yaml) and `agebot compare` can set the two side by side: rails
# on a 0.40 m circle, the effector's ball joints on a 0.05 m circle, rods 0.70 m. Masses:
# carriages with their wheels and belt clamps 0.30 kg, a rod pair of carbon tubes 2 x 0.03 kg,
# an effector with its hot end 0.30 kg.
# Base frame F_b: z up, its origin 1.0 m above the build plate, as robots/delta.yaml's at its
# motor axes: the rails start at the plate (z = -1.0 m), rail 1 at (0.40, 0).
name: linear-delta
description: >
  Linear Delta robot (three carriages on vertical rails, parallelogram rods, a translating
  effector): the kinematics of a Delta 3D printer, sized to run the rotary Delta's cycle.
parallel:
  - name: delta
    gravity: [0, 0, -9.81]
    platform:
      motion: translational
      # The effector 0.20 m above the build plate, on the axis.
      home: [0, 0, -0.80]
      body: {mass: 0.30, cg: [0, 0, 0], inertia: [[3.0e-4, 0, 0], [0, 3.0e-4, 0], [0, 0, 5.0e-4]]}
    chains:
      - name: rail
        # Copies at 0°, 120°, 240°, each base frame turned with its copy (x radially
        # outwards, z up along the rail).
        repeat: {count: 3, frames: rotated}
        base: [0.40, 0, -1.0]
        attach: [0.05, 0, 0]
        actuated: [carriage]
        joints:
          # The carriage: its height above the build plate (m). `alpha: 90deg` turns the
          # universal joint's first axis horizontal, tangent to the rail circle (the rod bar).
          - name: carriage
            type: prismatic
            alpha: 90deg
            link: {mass: 0.30, cg: [0, 0, 0], inertia: [[2e-4, 0, 0], [0, 2e-4, 0], [0, 0, 2e-4]]}
          # The universal joint at the carriage.
          - {name: rod1, type: revolute, alpha: 90deg}
          # The rod pair, 0.70 m (2 x 0.03 kg at the middle, slender-rod inertia m L² / 12).
          - name: rod2
            type: revolute
            a: 0.70
            link: {mass: 0.06, cg: [-0.35, 0, 0], inertia: [[1.0e-7, 0, 0], [0, 2.45e-3, 0], [0, 0, 2.45e-3]]}
        igm: {method: prismatic_distance, branch: above, passive: positive}
