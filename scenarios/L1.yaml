# L1: the U-ARM of Table 1 in the vertical plane balanced upright on its passive second joint,
# Spong's pendubot: an LQR designed on the linearisation about the upright equilibrium q* =
# (90, 0) deg, every passive joint free (docs/linearization.md). From 5 deg off upright, with the
# plant's friction and delta = 1.3 on the plant (the controller designs on the nominal arm).
# The passive joint's Coulomb friction, which no torque of joint 1 cancels, leaves a limit cycle
# of about 0.8 deg (period 1.3 s) about upright: the balance is judged within 1 deg. Without that
# friction the run converges to 1e-7 deg (tests/runtime/sim/lqr_runs_test.cc).
robot: ../robots/uarm2.yaml
delta: 1.3
duration_s: 5.0
control_period_s: 0.001
substeps: 4
initial_deg: [90, 5]
friction: {viscous: 0.001, coulomb: 0.002}
friction_smoothing_rad_s: 0.01
torque_limit: 50.0
tolerance: {angle_deg: 1.0}
controller:
  type: lqr
  setpoint_deg: [90, 0]
  weights: {q: [100, 100], qd: [1, 1], tau: 1}
