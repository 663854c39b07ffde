name: r
serial:
  - name: arm
    gravity: [0, 0, -9.81]
    joints:
      - {name: q1, type: revolute, a: 0.5}
    task: [{axis: rz}, {axis: rz}, {axis: x}, {axis: y}]
