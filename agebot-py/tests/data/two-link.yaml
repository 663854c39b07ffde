# A planar two-link arm (the base of two-link-sweep.yaml): gravity in the arm's plane (along
# -y), links of 0.5 and 0.4 m with their centres of gravity at mid-length.
name: two-link
serial:
  - name: arm
    gravity: [0, -9.81, 0]
    joints:
      - name: q1
        type: revolute
        a: 0.5
        link: {mass: 2, cg: [-0.25, 0, 0]}
      - name: q2
        type: revolute
        a: 0.4
        link: {mass: 1, cg: [-0.2, 0, 0]}
    task: [{axis: x}, {axis: y}]
