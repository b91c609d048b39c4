# 3 Barrett hands carry the 1.20 m beam (task T4), agents plan with DE; a1
# (and a2 with four) use Monte Carlo rollouts, the second-to-last agent is exact.
# GO is exact best-first branch and bound with pairwise collision tables.
trial:
  id: beam-T4-DE-3
  object: config/objects/beam.yaml
  metric: T4
  method: DE
  ps: 0.5
  seed: 43
  hypotheses: 60
  preplanner: primitive
  monte_carlo_samples: 32
  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a3, hand: config/hands/barrett_bh8_280.yaml}
