name: spatial5
serial:
  - name: chain
    gravity:
      - 0.5
      - -1.0
      - -9.7
    joints:
      - name: q1
        type: revolute
        d: 0.3
        a: 0.1
        alpha: 90deg
        offset: 0.2
        link:
          mass: 4
          cg:
            - 0.05
            - 0.1
            - -0.02
      - name: q2
        type: revolute
        a: 0.45
        alpha: -0.3
        link:
          mass: 3
          cg:
            - -0.2
            - 0.01
            - 0.03
      - name: q3
        type: prismatic
        t%YAML 1.2
heta: 0.7
        a: 0.05
        alpha: 90deg
        offset: 0.05
        link:
          mass: 2
          cg:
            - 0
            - 0
            - -0.1
      - name: q4
        type: revolute
        d: 0.2
        alpha: "-90deg"
        link:
          mass: 1
          cg:
            - 0.01
            - 0.02
            - 0.03
      - name: q5
        type: revolute
        a: 0.12
        alpha: 1.1
        link:
          mass: 0.5
          cg:
            - 0.03
            - 0
            - 0
    payload:
      mass: 1.2
      cg:
        - 0
        - 0.02
        - 0.1
    task:
      - axis: x
      - axis: true
      - axis: z
    igm:
      method: numeric
    name: chain
