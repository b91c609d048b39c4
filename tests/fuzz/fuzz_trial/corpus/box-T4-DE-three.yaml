# Three Barrett hands; a1 and a2 take the expectation over the agents after them
# (Monte Carlo for a1, with two agents still to come; exact for a2).
trial:
  id: box-T4-DE-three
  object: config/objects/box.yaml
  metric: T4
  method: DE
  ps: 0.5
  seed: 3
  hypotheses: 30
  preplanner: primitive
  monte_carlo_samples: 32
  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a3, hand: config/hands/barrett_bh8_280.yaml}
