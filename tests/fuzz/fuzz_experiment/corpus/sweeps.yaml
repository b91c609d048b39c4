# Beyond the paper: one-parameter sweeps around the paper's setting (two Barrett
# hands, N = 30, sigma_p 5 mm, sigma_r 2 deg, P_S 0.5, pose observations).
# Run: launch_scripts/run_experiments.sh config/experiments/sweeps.yaml out/sweeps --in-process
experiment:
  name: sweeps
  base_seed: 2027
  run_main: false            # only the sweeps below
  repetitions: 10
  hands:
    barrett: config/hands/barrett_bh8_280.yaml
    parallel_jaw: config/hands/parallel_jaw.yaml
  objects: [config/objects/box.yaml, config/objects/aeroplane.yaml]
  metrics: [T1, T3, T5]
  methods: [DI, DA, DE]
  hypotheses: 30
  teams: [[barrett, barrett]]
  preplanner: primitive
sweeps:
  # Observation noise: how much does a worse view of agent 1's grasp cost agent 2?
  - name: sigma_p
    parameter: sigma_position
    values: [0.0, 0.0025, 0.005, 0.01, 0.02]
    repetitions: 5
  # DE's success probability (DI and DA do not use it).
  - name: ps
    parameter: ps
    values: [0.1, 0.25, 0.5, 0.75, 1.0]
    methods: [DE]
    repetitions: 5
  # Hypotheses per agent, on the aeroplane (its primitive pre-planner closes 812
  # grasps; the box has only 288). DA is left out: its exact expectation needs
  # the full N x N matrix (250 000 pairs at N = 500).
  - name: hypotheses
    parameter: hypotheses
    values: [20, 50, 100, 250, 500]
    objects: [config/objects/aeroplane.yaml]
    metrics: [T3]
    methods: [DI, DE]
    repetitions: 3
  # Team size: DA/DE by Monte Carlo rollouts when two or more agents remain.
  # On the box with N = 40 (with N = 16 no three Barrett hands among the top
  # hypotheses are collision-free; on the aeroplane not even with N = 40).
  - name: agents
    parameter: agents
    values: [2, 3, 4]
    objects: [config/objects/box.yaml]
    metrics: [T3]
    hypotheses: 40
    monte_carlo_samples: 16
    repetitions: 3
  # Heterogeneous teams: Q_1 (agent 1's own hand at both poses) no longer
  # describes Q_T; the report gives the correlation of their best rows.
  - name: team
    parameter: team
    values: [[barrett, barrett], [barrett, parallel_jaw], [parallel_jaw, barrett], [parallel_jaw, parallel_jaw]]
    metrics: [T3]
    repetitions: 5
    estimate_correlation: true
  # Observation models: noisy palm pose (the paper's) vs noisy contacts.
  - name: observation
    parameter: observation_model
    values: [pose, contacts]
    sigma_position: 0.01
report:
  heatmaps: []
