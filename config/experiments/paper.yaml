# The paper's set-up (issue 11 item 5): trajectory pre-planner on the box,
# primitive on the aeroplane (paper Fig. 3a and the Fig. 4 caption), exact
# observation (sigma_p = sigma_r = 0), one pre-planning seed shared by the two
# identical Barrett hands (G1 = G2), one run per case, as in the paper.
# With exact observation and identical hands DE = GO by construction.
# The noisy, repeated extension is paper_noisy.yaml.
# Run: launch_scripts/run_experiments.sh config/experiments/paper.yaml out/paper --in-process
experiment:
  name: paper
  base_seed: 2026
  repetitions: 1
  hands:
    barrett: config/hands/barrett_bh8_280.yaml
  objects: [config/objects/box.yaml, config/objects/aeroplane.yaml]
  # NTS = epsilon. GO is computed in every trial; the NTS trials give the
  # epsilon-planned grasps whose task qualities Table I and Tables II/III need.
  metrics: [NTS, T1, T2, T3, T4, T5, T6]
  methods: [DI, DA, DE]
  ps: 0.5
  sigma_position: 0.0          # exact observation
  sigma_rotation_deg: 0.0
  observation_models: pose
  # N = 60 per agent (the paper does not give N): see docs/experiments.md.
  hypotheses: 60
  teams:
    - [barrett, barrett]
  preplanner: {box: trajectory, aeroplane: primitive}
  preplan_seed: shared
report:
  # Fig. 5 of the paper: the largest and smallest Table I cases it shows.
  heatmaps:
    - {object: box, metric: T3}
    - {object: aeroplane, metric: T1}
    - {object: box, metric: T5}
    - {object: aeroplane, metric: T6}
  heatmap_method: DE
  reference: config/experiments/paper_reference.yaml
