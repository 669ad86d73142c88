# twrist3 (../twrist3.yaml) under the joint-space VSC: the passive elbow to its
# set-point, braked, then the shoulder and the wrist (eqs. (18)-(21)). Short and cheap for
# `underact check --scenario` (numeric backend): q_c = (wrist, elbow) converges, the spec's
# default (shoulder, elbow) diverges (tests/runtime/cli/check_test.cc).
robot: ../twrist3.yaml
duration_s: 6.0
initial_deg: [-90, 0, 0]
controller:
  type: joint_vsc
  setpoint_deg: [-45, 30, 20]
  controlled: {gamma: 4, P: 30, eps: 0.1}
  braked: {gamma: 4, P: 30, eps: 0.1}
