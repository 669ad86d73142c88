# C2 (Table 4): C1 with the model error delta = 1.3: the U-ARM in the horizontal plane,
# x active, y passive (uarm2.yaml's control.cartesian). x^d is the paper's sine of amplitude 0.136 m and period 1 s, read
# literally: x^d(t) = x0 + A sin(2 pi t), moving at t = 0, from q1 = 90 deg
# (docs/reproduction.md, "The readings chosen").
# Paper: max |x~_a| = 0.005 m.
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
  type: cartesian_vsc
  reference:
    - sine: {amplitude: 0.136, period_s: 1.0}   # x, metres: x^d = x0 + A sin(2 pi t)
  gains: {gamma: 50, P: 100, eps: 0.1}                         # eqs. (23) (24) (12)
