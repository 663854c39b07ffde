name: r
serial:
  - name: arm
    gravity: [0, 1e308, -1e308]
    joints:
      - name: q1
        type: revolute
        a: 1e308
        d: -1.7976931348623157e308
        link: {mass: 1e308, cg: [1e308, 1e308, 1e308], inertia: [[1e308, 0, 0], [0, 1e308, 0], [0, 0, 1e308]]}
      - name: q2
        type: prismatic
        a: 4.9e-324
        alpha: 1e300deg
    task: [{axis: x}, {axis: y}]
