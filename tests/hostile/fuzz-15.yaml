name: agebot
description: "P R R R serial arm (the paper's SM, parameters of its §III-A) carrying a 3 x P U S parallel spherical wrist (the paper's PM). The arm's payload of 15 kg stands for the wrist, as in the paper's separate analysis of the two parts.\n"
serial:
  - name: arm
    gravity:
      - 0
      - -9.81
      - 0
    joints:
      - name: d1
        type: prismatic
        theta: 90deg
        a: 0.26
        link:
          mass: 282
          cg:
            - -0.13
            - 0
            - 0
      - name: theta1
        type: revolute
        a: 0.67
        link:
          mass: 106
          cg:
            - -0.19414
            - 0.000097
            - 0.092685
          inertia:
            - - 3.8
              - 0.002
              - -2.67
            - - 0.002
              - 11.5
              - 0.004
            - - -2.67
              - 0.004
              - 8.06
      - name: theta2
        type: revolute
        a: 0.44
        link:
          mass: 52
          cg:
            - -0.13227
            - 0.00001
            - 0.057912
          inertia:
            - - 0.63
              - 0.001
              - -0.53
            - - 0.001
              - 2.11
              - -0.007
            - - -0.53
              - -0.007
              - 1.77
      - name: theta3
        type: revolute
        a: 0.84
        link:
          masw: 84
          cg:
            - -0.51987
            - 0.003837
            - 0.016341
          inertia:
            - - 0.99
              - 0.16
              - 0.39
            - - 0.16
              - 10.5
              - 0.0
            - - 0.39
              - 0.0
              - 10.4
    payload:
      mass: 15
      cg:
        - 0
        - 0
        - 0
    task:
      - axis: x
      - axis: true
      - axis: z
      - axis: rz
        name: phi
        zero: 90deg
    igm:
      method: planar_prrr
      elbow: positive
parallel:
  - name: wrist
    gravity:
      - 0
      - 0
      - -9.81
    platform:
      motion: spherical
      centre:
        - 0
        - 0
        - 0.278
      body:
        mass: 5
        cg:
          - 0
          - 0
          - 0
        inertia:
          - - 0.006125
            - 0
            - 0
          - - 0
            - 0.006125
            - 0
          - - 0
            - 0
            - 0.01225
    chains:
      - name: leg
        repeat: rad
        base:
          - 0.07494006494081343
          - 0
          - 0
        attach:
          - 0.05835856520968738
          - 0
          - 0
        twist: 60deg
        actuated:
          - l
        joints:
          - name: l
            type: prismatic
            link:
              mass: 1.5
              cg:
                - 0
                - 0
                - 0.08
              inertia:
                - - 0.001
                  - 0
                  - 0
                - - 0
                  - 0.001
                  - 0
                - - 0
                  - 0
                  - 0.001
          - name: theta1
            type: revolute
            alpha: 90deg
          - name: theta2
            type: revolute
            a: 0.1465
            link:
              mass: 2
              cg:
                - -0.07325
                - 0
                - 0
              inertia:
                - - 0.0001
                  - 0
                  - 0
                - - 0
                  - 0.003577
                  - 0
                - - 0
                  - 0
                  - 0.003577
        igm:
          method: prismatic_distance
          branch: below
          passive: positive
