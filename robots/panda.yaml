# The Franka Emika Panda: a 7-revolute redundant arm, written in modified DH (Craig's
# convention, T(i-1 -> i) = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)), as Franka publishes it.
#
# Kinematics: Franka Control Interface documentation, "Robot and interface specifications",
# the Denavit-Hartenberg table (modified DH): d1 = 0.333, d3 = 0.316, a3 = 0.0825,
# a4 = -0.0825, d5 = 0.384, a6 = 0.088 m, alpha_{i-1} = [0, -pi/2, pi/2, pi/2, -pi/2, pi/2,
# pi/2], and the flange frame F_F at d = 0.107 m along z7 (here the `tool`). The same numbers
# are the joint origins of franka_ros' franka_description/robots/panda/panda.urdf.xacro, whose
# link frames are these modified-DH frames.
#
# Masses, centres of gravity and inertias of links 1-7: C. Gaz, M. Cognetti, A. Oliva,
# P. Robuffo Giordano, A. De Luca, "Dynamic Identification of the Franka Emika Panda Robot
# With Retrieval of Feasible Parameters Using Penalty-Based Optimization", IEEE Robotics and
# Automation Letters 4(4), 2019, as franka_description ships them (copied here from
# example-robot-data's panda_description/urdf/panda.urdf, Apache-2.0): each in link i's
# modified-DH frame F_i, inertias about the centre of gravity in F_i's axes. Link 0 (the
# base) does not move and is not in the file; neither is the Franka Hand (0.73 kg), which a
# `payload:` can add.
#
# Limits: the datasheet's position, velocity and torque limits (the same in the URDF); the
# acceleration limits are Franka's 15, 7.5, 10, 12.5, 15, 20, 20 rad/s².
# Base frame: z0 up along joint 1's axis; q = 0 is the arm straight up.
name: panda
description: >
  Franka Emika Panda (7R, redundant), Franka's modified DH table, Gaz et al. 2019 inertial
  parameters, joint limits from the datasheet; position and orientation task, numeric IGM.

serial:
  - name: arm
    convention: modified_dh
    gravity: [0, 0, -9.81]
    joints:
      - name: q1
        type: revolute
        d: 0.333
        limits: {position: [-2.8973, 2.8973], velocity: 2.175, acceleration: 15, effort: 87}
        link:
          mass: 4.970684
          cg: [0.003875, 0.002081, -0.04762]
          inertia: [[0.70337, -0.000139, 0.006772], [-0.000139, 0.70661, 0.019169], [0.006772, 0.019169, 0.009117]]
      - name: q2
        type: revolute
        alpha: -90deg
        limits: {position: [-1.7628, 1.7628], velocity: 2.175, acceleration: 7.5, effort: 87}
        link:
          mass: 0.646926
          cg: [-0.003141, -0.02872, 0.003495]
          inertia: [[0.007962, -0.003925, 0.010254], [-0.003925, 0.02811, 0.000704], [0.010254, 0.000704, 0.025995]]
      - name: q3
        type: revolute
        alpha: 90deg
        d: 0.316
        limits: {position: [-2.8973, 2.8973], velocity: 2.175, acceleration: 10, effort: 87}
        link:
          mass: 3.228604
          cg: [0.027518, 0.039252, -0.066502]
          inertia: [[0.037242, -0.004761, -0.011396], [-0.004761, 0.036155, -0.012805], [-0.011396, -0.012805, 0.01083]]
      - name: q4
        type: revolute
        alpha: 90deg
        a: 0.0825
        limits: {position: [-3.0718, -0.0698], velocity: 2.175, acceleration: 12.5, effort: 87}
        link:
          mass: 3.587895
          cg: [-0.05317, 0.104419, 0.027454]
          inertia: [[0.025853, 0.007796, -0.001332], [0.007796, 0.019552, 0.008641], [-0.001332, 0.008641, 0.028323]]
      - name: q5
        type: revolute
        alpha: -90deg
        a: -0.0825
        d: 0.384
        limits: {position: [-2.8973, 2.8973], velocity: 2.61, acceleration: 15, effort: 12}
        link:
          mass: 1.225946
          cg: [-0.011953, 0.041065, -0.038437]
          inertia: [[0.035549, -0.002117, -0.004037], [-0.002117, 0.029474, 0.000229], [-0.004037, 0.000229, 0.008627]]
      - name: q6
        type: revolute
        alpha: 90deg
        limits: {position: [-0.0175, 3.7525], velocity: 2.61, acceleration: 20, effort: 12}
        link:
          mass: 1.666555
          cg: [0.060149, -0.014117, -0.010517]
          inertia: [[0.001964, 0.000109, -0.001158], [0.000109, 0.004354, 0.000341], [-0.001158, 0.000341, 0.005433]]
      - name: q7
        type: revolute
        alpha: 90deg
        a: 0.088
        limits: {position: [-2.8973, 2.8973], velocity: 2.61, acceleration: 20, effort: 12}
        link:
          mass: 0.735522
          cg: [0.010517, -0.004252, 0.061597]
          inertia: [[0.012516, -0.000428, -0.001196], [-0.000428, 0.010027, -0.000741], [-0.001196, -0.000741, 0.004815]]
    tool: {xyz: [0, 0, 0.107]}      # the flange F_F, as Franka's table
    task:
      - {axis: x}
      - {axis: y}
      - {axis: z}
      - {axis: orientation, convention: rpy}
    igm: {method: numeric}
