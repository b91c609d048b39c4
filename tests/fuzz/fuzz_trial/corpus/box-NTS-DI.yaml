# The task-independent baseline: epsilon (NTS) as the metric, DI as the method.
trial:
  id: box-NTS-DI
  object: config/objects/box.yaml
  metric: NTS
  method: DI
  seed: 42
  hypotheses: 40
  preplanner: primitive
  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}
