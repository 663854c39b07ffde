# The paper's comparison (§IV): the standard AGEBOT against its 2SCARA alternative, along the
# paper's two scenarios (the arm's path A-B-C-D and the wrist's three rotations), with the
# paper's 5 kg payload; the workspace figure is the arm's (its flange in the world's x-y
# plane). `agebot compare robots/agebot.yaml robots/agebot-2scara.yaml` reads this file
# (docs/comparison-format.md).
designs: [../robots/agebot.yaml, ../robots/agebot-2scara.yaml]
scenarios: [../scenarios/agebot-arm.yaml, ../scenarios/agebot-wrist.yaml]
payload: {mass: 5, source: "the paper's"}
workspace_group: arm
