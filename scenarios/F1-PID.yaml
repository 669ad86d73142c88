# F1-PID (beyond the paper): F1 under the computed-torque PID of Arai and Tachi (1991), the
# same torque laws (20) and (21) with qdd^r = qdd^d + K_d q~dot + K_p q~ + K_i int q~, saturated
# at F1's peak torque and at the smallest gain scale that reaches it (match_peak_torque), as
# the paper compares its VSC with the PID (§5).
robot: ../robots/iiwa7.yaml
delta: 1.3
duration_s: 10.0
control_period_s: 0.001
substeps: 4
initial_deg: [0, 90, 0, -60, 0, 0, 0]     # the upper arm horizontal
controller:
  type: joint_pid
  setpoint_deg: [20, 90, 10, -90, 10, 20, 0]   # the forearm hanging
  controlled: {kp: 3, kd: 3, ki: 1}    # on q_c = (joints 1, 3, 5, 6, 7, 4), eq. (20)
  braked: {kp: 3, kd: 3, ki: 1}        # on the six active joints once 4 is braked, eq. (21)
  gain_scale: 5.0                      # the search's starting point
  match_peak_torque: F1.yaml
