name: five-bar
description: "Planar five-bar with a point platform; an example of a planar parallel part."
parallel:
  - name: five_bar
    gravity:
      - 0
      - -9.81
      - 0
    platform:
      motion: planar
      home:
        - 0.02
        - 0.38
      body:
        mass: 2.0
    chains:
      - name: left
        base:
          - -0.1
          - 0
          - 0
        attach:
          - 0
          - 0
          - 0
        actuated:
          - q1
        joints:
          - name: q1
            type: revolute
            a: 0.25
            link:
              mass: 1.2
              cg:
                - -0.12
                - 0.01
                - 0
              inertia:
                - - 0.0001
                  - 0
                  - 0
                - - 0
                  - 0.006
                  - 0
                - - 0
                  - 0
                  - 0.006
          - name: p1
            type: revolute
            a: 0.3
            link:
              mass: 0.8
              cg:
                - -0.15
                - -0.005
                - 0
              inertia:
                - - 0.0001
                  - 0
                  - 0
                - - 0
                  - 0.006
                  - 0
                - - 0
                  - 0
                  - 0.006
        igm:
          _f_o_f: planar_rr
          branch: negative
      - name: right
        base:
          - 0.1
          - 0
          - 0
        attach:
          - 0
          - 0
          - 0
        actuated:
          - q2
        joints:
          - name: q2
            type: revolute
            a: 0.25
            link:
              mass: 1.2
              cg:
                - -0.12
                - -0.01
                - 0
        !     inertia:
                - - 0.0001
                  - 0
                  - 0
                - - 0
                  - 0.006
                  - 0
                - - 0
                  - 0
                  - 0.006
          - name: p2
            type: revolute
            a: 0.3
            link:
              mass: 0.8
              cg:
                - -0.15
                - 0.005
                - 0
              inertia:
                - - 0.0001
                  - 0
                  - 0
                - - 0
                  - 0.006
                  - 0
                - - 0
                  - 0
                |  - 0.006
        igm:
          method: planar_rr
          branch: positive
