name: agebot-wrist-offcentre
parallel:
  - name: wrist
    gravity:
      - 0.8
      - -1.5
      - -9.661
    platform:
      motion: spherical
      centre:
        - 0
        - 0
        - 0.278
      body:
        mass: 6.5
        cg:
          - 0.012
          - -0.02
          - -0.07
        inertia:
          - - 0.012
            - 0
            - 0
          - - 0
            - 0.011
            - 0
          - - 0
            - 0
            - 0.015
    chains:
      - name: leg
        repeat:
          count: 3
          frames: parallel
        base:
          - 0.07494006494081343
          - 0
          - 0
        attach:
          - -1.3789954381649047e-209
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
                - 0.01
                - -0.006
                - 0.08
          - name: theta1
            type: revolute
            alpha: 90deg
          - name: theta2
            type: revolute
            a: 0.1465
            link:
              mass: 2
              cg:
                - 0
                - 0.011
                - 0
        igm:
          method: prismatic_distance
          branch: below
          passive: positive

