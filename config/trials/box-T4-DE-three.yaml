# Three Barrett hands; a1 and a2 take the expectation over the agents after them
# (Monte Carlo for a1, with two agents still to come; exact for a2).
# Outcome (cograsp-plan --trial config/trials/box-T4-DE-three.yaml --out OUT):
# a1 takes 25, a2 takes 28, a3 takes 21: achieved = GO = 0.138 (the GO triple in
# another order). The box is tight for three hands: a1's and a2's grasps are a few
# millimetres apart, so with sigma_p = 5 mm and sigma_r = 2 deg the two grasps a3
# observes (re-created with its own hand) overlap each other. a3 judges collisions
# only between each of its options and each observed grasp (OwnHandOracle's
# contract), so five of its 30 options remain collision-free and it takes the best.
# With sigma = 0 the outcome is the same; before issue 16.2 the overlap made every
# option a collision and a3 fell back to hypothesis 0, which collides.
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
