# A two-finger parallel-jaw gripper (DESIGN 5.1): one DOF closes both jaws; each jaw
# stops on its own when it touches (freeze: chain), like a self-centring gripper.
name: parallel_jaw
urdf: parallel_jaw.urdf
friction: 0.5
palm:
  link: palm
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
approach_axis: [0, 0, 1]
thumb_axis: [0, 1, 0]
dofs:
  - {name: grip, joint: jaw_left_joint, closes: true, close_to: upper, freeze: chain}
preshapes:
  open: {grip: 0.0}
