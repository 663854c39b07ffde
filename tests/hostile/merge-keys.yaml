defaults: &row {type: revolute, a: 0.5}
name: r
serial:
  - name: arm
    gravity: [0, 0, -9.81]
    joints:
      - <<: *row
        name: q1
