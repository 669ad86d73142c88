# C1 (Table 4): the U-ARM in the horizontal plane, x active, y passive (uarm2.yaml's
# control.cartesian), delta = 1.0. x^d is a sine of amplitude 0.136 m and period 1 s that starts
# at rest where the tip starts: x^d(t) = x0 - A + A cos(2 pi t) (phase 90 deg, offset anchored).
# Paper: max |x~_a| = 0.005 m.
robot: ../robots/uarm2.yaml
gravity: [0.0, 0.0]
delta: 1.0
duration_s: 5.0
control_period_s: 0.001
substeps: 4
initial_deg: [60, -60]
friction: {viscous: 0.01, coulomb: 0.02}
friction_smoothing_rad_s: 0.01
torque_limit: 50.0
controller:
  type: cartesian_vsc
  reference:
    - sine: {amplitude: 0.136, period_s: 1.0, phase_deg: 90}   # x, metres
  gains: {gamma: 50, P: 100, eps: 0.1}                         # eqs. (23) (24) (12)
