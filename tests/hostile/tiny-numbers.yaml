name: r
serial:
  - name: arm
    gravity: [0, 0, -4.9e-324]
    joints:
      - {name: q1, type: revolute, a: 1e-300, link: {mass: 4.9e-324, inertia: [[1e-320, 0, 0], [0, 1e-320, 0], [0, 0, 1e-320]]}}
      - {name: q2, type: revolute, a: 1e-300}
    task: [{axis: x}, {axis: y}]
    igm: {method: numeric}
