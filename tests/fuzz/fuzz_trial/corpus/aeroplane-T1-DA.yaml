# Two Barrett hands lift the aeroplane (task T1: gravity compensation with a
# disturbance torque about x), agent a1 plans with DA.
trial:
  id: aeroplane-T1-DA
  object: config/objects/aeroplane.yaml
  metric: T1
  method: DA
  ps: 0.5
  seed: 7
  hypotheses: 60
  preplanner: primitive
  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}
