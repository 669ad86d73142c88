# F1 (beyond the paper): a 7-DoF KUKA LBR iiwa whose joint 4 (the elbow) has failed: its motor
# is gone, its brake works. The joint VSC brings the failed elbow from -60 to -90 deg (the forearm
# hanging below the horizontal upper arm) through the dynamic coupling, driven by joint 2 (the q_c
# `underact check` recommends, robots/iiwa7.yaml), brakes it, then brings the six active joints to
# their set-points, every joint within the URDF's limits (the driving joint 2 swings to 110 deg of
# its 120). Other set-points can swing joint 2 past its limit or spin it: docs/scenario.md. Gravity on (the URDF's -z),
# the true arm 30 % heavier than the model (delta = 1.3 on the plant), the URDF's damping as
# viscous friction and its efforts (300 N m) as torque limits.
robot: ../robots/iiwa7.yaml
delta: 1.3
duration_s: 10.0
control_period_s: 0.001
substeps: 4
initial_deg: [0, 90, 0, -60, 0, 0, 0]     # the upper arm horizontal
controller:
  type: joint_vsc
  setpoint_deg: [20, 90, 10, -90, 10, 20, 0]   # the forearm hanging
  controlled: {gamma: 12, P: 25, eps: 0.1}   # q_c = (joints 1, 3, 5, 6, 7, 4): eqs. (18) (19) (20)
  braked: {gamma: 12, P: 100, eps: 0.1}      # q_a = the six active joints once 4 is braked: eq. (21)
