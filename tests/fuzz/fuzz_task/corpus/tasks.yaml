# Task wrench sets Q (DESIGN §4.4), in the scaled wrench coordinates of §4.1:
# [fx, fy, fz, tau_x, tau_y, tau_z], torques divided by R_max.
#
# A standard task has a nominal force f, disturbance torque axes A with magnitude
# tau, and a background level delta > 0 that keeps 0 inside Q:
#   Q = co({+-delta e_i : i = 1..6} U {f + sum_{a in A} s_a tau e_a : s in {-1,1}^|A|})
# Gravity acts along -Y, so holding the object needs the force +e_fy.
tasks:
  - name: T1            # vertices e_fy +- e_tau_x
    force: [0, 1, 0, 0, 0, 0]
    torque_axes: [tau_x]
    torque: 1.0
    background: 0.2
  - name: T2            # e_fy +- e_tau_y
    force: [0, 1, 0, 0, 0, 0]
    torque_axes: [tau_y]
    torque: 1.0
    background: 0.2
  - name: T3            # e_fy +- e_tau_z
    force: [0, 1, 0, 0, 0, 0]
    torque_axes: [tau_z]
    torque: 1.0
    background: 0.2
  - name: T4            # e_fy +- e_tau_x +- e_tau_y
    force: [0, 1, 0, 0, 0, 0]
    torque_axes: [tau_x, tau_y]
    torque: 1.0
    background: 0.2
  - name: T5            # e_fy +- e_tau_x +- e_tau_z
    force: [0, 1, 0, 0, 0, 0]
    torque_axes: [tau_x, tau_z]
    torque: 1.0
    background: 0.2
  - name: T6            # e_fy +- e_tau_y +- e_tau_z
    force: [0, 1, 0, 0, 0, 0]
    torque_axes: [tau_y, tau_z]
    torque: 1.0
    background: 0.2

# A custom task lists its vertices explicitly; the background vertices
# +-delta e_i are added to them. Example (uncomment to use):
#
#  - name: lift_and_twist
#    background: 0.2
#    vertices:
#      - [0, 1, 0, 0, 0,  0.5]
#      - [0, 1, 0, 0, 0, -0.5]
#      - [0, 1.5, 0, 0, 0, 0]
