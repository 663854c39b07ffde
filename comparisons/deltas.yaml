# The rotary Delta against the linear Delta (the same 3-leg, translating-plate architecture,
# rotary arms against vertical rails), each along the other's cycle as well as its own: the
# standard 25/305/25 mm pick-and-place cycle and the linear Delta's square. The payload is the
# IRB 360-1/1130's rated 1 kg (robots/delta.yaml carries it on its plate); the workspace
# figure is the plate centre's (`delta`, the parallel part's x, y, z). `agebot compare
# robots/delta.yaml robots/linear-delta.yaml` reads this file (docs/comparison-format.md).
designs: [../robots/delta.yaml, ../robots/linear-delta.yaml]
scenarios: [../scenarios/delta-pick-place.yaml, ../scenarios/linear-delta-square.yaml]
payload: {mass: 1, source: "the IRB 360-1/1130's rated payload"}
workspace_group: delta
