# A rotary Delta robot of the FlexPicker class (R. Clavel's Delta, the architecture of the ABB
# IRB 360): three upper arms turned by motors whose axes are tangent to the base circle, each
# carrying a parallelogram (two parallel rods with ball joints) down to the travelling plate,
# which the three parallelograms keep level, so the platform only translates
# (`motion: translational`, X = [x, y, z] of the plate centre).
#
# Model of an arm (docs/robot-format.md, "Translational platforms"): the actuated revolute (the
# upper arm, 0.35 m), then a universal joint at the elbow (two passive revolutes whose axes
# meet: the first along the elbow bar, parallel to the motor axis, the second across it) and
# the distal rod, 0.80 m, to the plate point D_i. These are the parallelogram's kinematics: the
# rod's direction is the parallelogram's, and the plate keeps its orientation by construction.
# Closed-form chain IGM (`revolute_distance`, knee out).
#
# Where the numbers come from. The "-1/1130" of the IRB 360-1/1130 is its payload (1 kg) and
# the diameter of its working range (1130 mm); ABB does not publish its link lengths or masses.
# The dimensions here were chosen for that class: base circle 0.20 m (motor axes), plate circle
# 0.05 m, upper arm 0.35 m, rods 0.80 m, so that a cylinder 1130 mm across and 250 mm high,
# its top 0.60 m below the motor axes (z from -0.60 to -0.85 m), is reachable knee out and
# regular (tests/delta.rs checks it). The masses are estimates for carbon-fibre arms: an upper arm of 1.2 kg (tube
# and hub, centre of gravity at its middle), a rod pair of 2 x 0.15 kg, a 0.6 kg plate with a
# 1 kg payload (1.6 kg). The motors' rotor and gear inertia is not modelled.
# Base frame F_b: z up, the motor axes in the plane z = 0, chain 1's motor at (0.20, 0, 0).
name: delta
description: >
  Rotary Delta robot of the FlexPicker class (3 upper arms, parallelogram forearms, a
  translating plate); dimensions chosen for a 1130 mm working diameter, masses estimated.
parallel:
  - name: delta
    gravity: [0, 0, -9.81]
    platform:
      motion: translational
      # The plate centre 0.75 m below the motor axes, on the axis (the working cylinder's
      # middle height).
      home: [0, 0, -0.75]
      # The plate (0.6 kg) and a 1 kg payload at its centre: 1.6 kg.
      body: {mass: 1.6, cg: [0, 0, 0], inertia: [[1.5e-3, 0, 0], [0, 1.5e-3, 0], [0, 0, 2.5e-3]]}
    chains:
      - name: arm
        # Copies at 0°, 120°, 240°, each base frame turned with its copy: x radially outwards,
        # `rotation` turns z (the motor axis) onto the tangent, so y points down: the arm angle
        # is 0 with the upper arm horizontal outwards and grows as it swings down.
        repeat: {count: 3, frames: rotated}
        base: [0.20, 0, 0]
        rotation: [-90deg, 0, 0]
        attach: [0.05, 0, 0]
        actuated: [motor]
        joints:
          # The upper arm, 0.35 m: 1.2 kg, a tube about its middle (m L² / 12 across it).
          - name: motor
            type: revolute
            a: 0.35
            link: {mass: 1.2, cg: [-0.175, 0, 0], inertia: [[2.0e-4, 0, 0], [0, 1.225e-2, 0], [0, 0, 1.225e-2]]}
          # The elbow: a universal joint (first axis along the elbow bar, parallel to the
          # motor axis; the second across it).
          - {name: elbow1, type: revolute, alpha: 90deg}
          # The parallelogram, 0.80 m: its two rods (2 x 0.15 kg) move as this one rod
          # translated along the elbow bar, so one link with their mass at the middle and the
          # slender-rod inertia (m L² / 12 across it) has their exact gravity and kinetic
          # energy.
          - name: elbow2
            type: revolute
            a: 0.80
            link: {mass: 0.30, cg: [-0.40, 0, 0], inertia: [[1.0e-6, 0, 0], [0, 1.6e-2, 0], [0, 0, 1.6e-2]]}
        igm: {method: revolute_distance, branch: positive, passive: positive}
