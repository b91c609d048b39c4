# A heterogeneous team: a Barrett hand and a parallel-jaw gripper. a1's own-hand
# matrix Q_1 is no longer a good estimate of the true QT; the contacts model.
trial:
  id: box-T3-DE-mixed
  object: config/objects/box.yaml
  metric: T3
  method: DE
  ps: 0.5
  seed: 42
  hypotheses: 60
  preplanner: primitive
  observation: {model: contacts, sigma_position: 0.005, sigma_rotation_deg: 2.0, sigma_contact: 0.003}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/parallel_jaw.yaml}
