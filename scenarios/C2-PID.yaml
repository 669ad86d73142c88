# C2-PID: C2 under the PID scheme of Arai et al. (1993): the same torque law (12) with
# xdd^r = xdd^d + K_d x~dot + K_p x~ + K_i int x~. The base gains put the three poles of the error
# loop at -1 rad/s; the gain scale lambda multiplies them and is searched so that the peak torque
# equals C2's (match_peak_torque), as the paper does for a fair comparison (§5).
robot: ../robots/uarm2.yaml
gravity: [0.0, 0.0]
delta: 1.3
delta_on: plant   # the true arm is 1.3 x the model (docs/reproduction.md, "The readings chosen")
duration_s: 5.0
control_period_s: 0.001
substeps: 4
initial_deg: [90, -90]
friction: {viscous: 0.001, coulomb: 0.002}
friction_smoothing_rad_s: 0.01
torque_limit: 50.0
controller:
  type: cartesian_pid
  reference:
    - sine: {amplitude: 0.136, period_s: 1.0}   # x, metres: x^d = x0 + A sin(2 pi t)
  gains: {kp: 3, kd: 3, ki: 1}
  gain_scale: 5.0
  match_peak_torque: C2.yaml
