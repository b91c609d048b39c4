# A test-only trial for the replay page: three agents with mixed hands (two
# Barrett hands and a parallel-jaw gripper), few hypotheses so that it runs fast.
trial:
  id: box-T3-DI-three
  object: config/objects/box.yaml
  metric: T3
  method: DI
  seed: 7
  hypotheses: 12
  preplanner: primitive
  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/parallel_jaw.yaml}
    - {id: a3, hand: config/hands/barrett_bh8_280.yaml}
