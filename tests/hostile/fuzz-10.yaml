name: rus-wrist
desrciption: "3-RUS spherical wrist with tangential crank axes; an example of a parallel part that is not AGEBOT's."
parallel:
  - name: wrist
    gravity:
      - 0
      - 0
      - -9.81
    chains:
      - name: arm
        repeat:
          count: 3
          frames: rotated
        base:
          - 0.1
          - 0
          - 0
        rotation:
          - "-90deg"
          - 0
          - 0
        attach:
          - 0.06
          - 0
          - 0
        twist: 30deg
        actuated:
          - crank
        joints:
          - name: crank
            type: revolute
            a: 0.05
            link:
              mass: 0.4
              cg:
                - -0.025
                - 0
                - 0
              inertia:
                - - 0.00002
                  - 0
                  - 0
                - - 0
                  - 0.0001
                  - 0
                - - 0
                  - 0
                  - 0.0001
          - name: u1
            type: revolute
            alpha: 90deg
          - name: u2
            type: revolute
            a: 0.13
            link:
              mass: 0.3
              cg:
                - -0.065
                - 0
                - 0
              inertia:
                - - 0.00001
                  - 0
                  - 0
                - - 0
                  - 0.00043
                  - 0
                - - 0
                  - 0
                  - 0.00043
        igm:
          method: numeric
          seed:
            - "-35deg"
            - "-100deg"
            - 15deg
