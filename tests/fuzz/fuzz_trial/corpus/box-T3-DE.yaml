# The shipped default: two Barrett hands lift the box (task T3: gravity
# compensation with a disturbance torque about z), agent a1 plans with DE.
trial:
  id: box-T3-DE
  object: config/objects/box.yaml
  metric: T3                 # a task name, or NTS for epsilon
  method: DE                 # DI | DA | DE  (GO is always computed)
  ps: 0.5
  seed: 42
  hypotheses: 60             # N kept per agent
  preplanner: primitive      # or trajectory
  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}
