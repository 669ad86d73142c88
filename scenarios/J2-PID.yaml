# J2-PID: J2 under the computed-torque PID scheme of Arai and Tachi (1991): the same
# torque laws (20) and (21) with qdd^r = qdd^d + K_d q~dot + K_p q~ + K_i int q~. The base gains
# put the three poles of each error loop at -1 rad/s; the gain scale lambda multiplies them
# (K_p lambda^2, K_d lambda, K_i lambda^3) and is searched so that the peak torque equals J2's
# (match_peak_torque), as the paper does for a fair comparison (§5).
robot: ../robots/uarm2.yaml
delta: 1.3
delta_on: plant   # the true arm is 1.3 x the model (docs/reproduction.md, "The readings chosen")
duration_s: 10.0
control_period_s: 0.001
substeps: 4
initial_deg: [-45, 90]
friction: {viscous: 0.001, coulomb: 0.002}
friction_smoothing_rad_s: 0.01
torque_limit: 50.0
controller:
  type: joint_pid
  setpoint_deg: [90, 0]
  controlled: {kp: 3, kd: 3, ki: 1}    # on q_c = (q2), eq. (20)
  braked: {kp: 3, kd: 3, ki: 1}        # on q_a = (q1) once q2 is braked, eq. (21)
  brake: {position_rad: 0.0015, velocity_rad_s: 0.001}
  wrap_after_brake: once   # q~_a wrapped into (-180, 180] once (21) takes over, then continuous
  gain_scale: 5.0                      # the search's starting point
  match_peak_torque: J2.yaml
