# A 1.20 x 0.10 x 0.10 m beam (long axis x): long enough for four Barrett hands side
# by side along it (each hand's fingers span about 0.07 m along x and its palm
# about 0.11 m, so four hands fit with room to spare), and of the box's 0.10 m
# section, so each hand grasps it as it grasps the box. Used by the team trials
# (config/trials/beam-*.yaml) and the M-agent benchmarks.
name: beam
mesh: box.obj
scale: [1.20, 0.10, 0.10]
pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
primitives:
  - {type: box, pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}, size: [1.20, 0.10, 0.10]}
