# Barrett BH8-280 (DESIGN 5.1). Kinematics and box geometry in the URDF, generated
# by common/model/tools/make_barrett_urdf.py from GraspIt!'s DH figures.
name: barrett_bh8_280
description: >
  Palm 0.089 x 0.109 x 0.060 m box (face at z = 0), three 0.02 m square fingers
  (proximal 0.070 m, distal 0.055 m). Fingers 1 and 2 spread about the palm normal
  (one DOF, 0..pi); each finger flexes 0..144 deg with the distal joint at 1/3 of the
  proximal (URDF mimic) and breaks away when the proximal link touches.
urdf: barrett_bh8_280.urdf
friction: 0.4
palm:
  link: palm
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
approach_axis: [0, 0, 1]
thumb_axis: [0, -1, 0]
dofs:
  - {name: spread, joint: f1_spread, closes: false}
  - {name: f1, joint: f1_proximal_joint, closes: true, close_to: upper, freeze: chain}
  - {name: f2, joint: f2_proximal_joint, closes: true, close_to: upper, freeze: chain}
  - {name: f3, joint: f3_proximal_joint, closes: true, close_to: upper, freeze: chain}
preshapes:
  open: {spread: 0.0, f1: 0.0, f2: 0.0, f3: 0.0}
  two_opposite_one: {spread: 0.0}
  spherical: {spread: 1.0471975512}
  t_shape: {spread: 1.5707963268}
