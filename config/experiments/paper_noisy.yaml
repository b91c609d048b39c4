# The extension of the paper's study (issue 11 item 5): its set-up (paper.yaml:
# trajectory pre-planner on the box, primitive on the aeroplane, shared
# pre-planning seed) with noisy observation of agent 1's grasp (sigma_p 5 mm,
# sigma_r 2 deg) and 10 independent repetitions. Each repetition is a new scene:
# the object at a random placement (yaw within +-10 deg about +Y, offsets within
# +-1 cm along x and z) and seeded pre-planner sampling, so GO varies between
# repetitions and the report's intervals and sign tests are over repetitions.
# Sweeps: DA against N, the P_S sweep, sigma_p and sigma_r swept separately
# with the other at 0.
# Run: launch_scripts/run_experiments.sh config/experiments/paper_noisy.yaml out/paper_noisy --in-process
experiment:
  name: paper_noisy
  base_seed: 2026
  repetitions: 10
  hands:
    barrett: config/hands/barrett_bh8_280.yaml
  objects: [config/objects/box.yaml, config/objects/aeroplane.yaml]
  metrics: [NTS, T1, T2, T3, T4, T5, T6]
  methods: [DI, DA, DE]
  ps: 0.5
  sigma_position: 0.005        # metres
  sigma_rotation_deg: 2.0
  observation_models: pose
  hypotheses: 60
  teams:
    - [barrett, barrett]
  preplanner: {box: trajectory, aeroplane: primitive}
  preplan_seed: shared
  sampling_jitter: true
  placement: {yaw_deg: 10, offset_m: 0.01}
sweeps:
  # DA against N: eq. (6) averages over agent 1's own N hypotheses, so DA's
  # choice moves with N (issue 11: box T2 loses 0 / 7 / 14 / 33 % at N <= 30 / 40
  # / 50 / 60). Noise-free, so only N varies.
  - name: hypotheses
    parameter: hypotheses
    values: [10, 20, 30, 40, 50, 60, 80, 100]
    metrics: [T1, T2, T3]
    methods: [DI, DA, DE]
    sigma_position: 0.0
    sigma_rotation_deg: 0.0
    repetitions: 3
  # DE's success probability (DI and DA do not use it).
  - name: ps
    parameter: ps
    values: [0.1, 0.25, 0.5, 0.75, 1.0]
    metrics: [T1, T3, T5]
    methods: [DE]
    repetitions: 3
  # Position noise alone (sigma_r = 0).
  - name: sigma_p
    parameter: sigma_position
    values: [0.0, 0.0025, 0.005, 0.01, 0.02]
    metrics: [T1, T3, T5]
    sigma_rotation_deg: 0.0
    repetitions: 3
  # Rotation noise alone (sigma_p = 0).
  - name: sigma_r
    parameter: sigma_rotation_deg
    values: [0.0, 1.0, 2.0, 5.0, 10.0]
    metrics: [T1, T3, T5]
    sigma_position: 0.0
    repetitions: 3
report:
  heatmaps:
    - {object: box, metric: T3}
    - {object: aeroplane, metric: T1}
  heatmap_method: DE
  reference: config/experiments/paper_reference.yaml
