# A small experiment for the end-to-end test: 1 object x (NTS + 2 tasks) x 3
# methods x 2 repetitions with N = 8, plus a two-value sweep.
experiment:
  name: small
  base_seed: 5
  repetitions: 2
  hands: {barrett: config/hands/barrett_bh8_280.yaml}
  objects: [config/objects/box.yaml]
  metrics: [NTS, T3, T5]
  methods: [DI, DA, DE]
  hypotheses: 8
  teams: [[barrett, barrett]]
sweeps:
  - {name: noise, parameter: sigma_position, values: [0.0, 0.02], metrics: [T3], methods: [DI, DE]}
report:
  heatmaps: [{object: box, metric: T3}]
  reference: config/experiments/paper_reference.yaml
