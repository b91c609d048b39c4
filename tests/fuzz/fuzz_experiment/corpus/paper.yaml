# The paper's study (Tables I-IV, Fig. 5), with 10 repetitions (independent
# observation-noise draws) instead of the paper's single run per case.
# Run: launch_scripts/run_experiments.sh config/experiments/paper.yaml out/paper --in-process
experiment:
  name: paper
  base_seed: 2026
  repetitions: 10
  hands:
    barrett: config/hands/barrett_bh8_280.yaml
  objects: [config/objects/box.yaml, config/objects/aeroplane.yaml]
  # NTS = epsilon. GO is computed in every trial; the NTS trials give the
  # epsilon-planned grasps whose task qualities Table I and Tables II/III need.
  metrics: [NTS, T1, T2, T3, T4, T5, T6]
  methods: [DI, DA, DE]
  ps: 0.5
  sigma_position: 0.005        # metres
  sigma_rotation_deg: 2.0
  observation_models: pose
  # N = 60 per agent (the paper does not give N): see docs/experiments.md.
  hypotheses: 60
  teams:
    - [barrett, barrett]
  preplanner: primitive
report:
  # Fig. 5 of the paper: the largest and smallest Table I cases it shows.
  heatmaps:
    - {object: box, metric: T3}
    - {object: aeroplane, metric: T1}
    - {object: box, metric: T5}
    - {object: aeroplane, metric: T6}
  heatmap_method: DE
  reference: config/experiments/paper_reference.yaml
