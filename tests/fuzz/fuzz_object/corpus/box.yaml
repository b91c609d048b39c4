# A 0.40 x 0.10 x 0.10 m box (long axis x), long enough for two Barrett hands side
# by side across its 0.10 m width (each hand's fingers span about 0.07 m along x).
name: box
mesh: box.obj
scale: [0.40, 0.10, 0.10]
pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
primitives:
  - {type: box, pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}, size: [0.40, 0.10, 0.10]}
