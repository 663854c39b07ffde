name: r
name: s
serial:
  - name: arm
    gravity: [0, 0, -9.81]
    joints:
      - {name: q1, type: revolute, a: 0.5, a: 0.6}
