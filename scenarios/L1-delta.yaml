# L1-delta: L1 with the plant's masses and inertias delta = 2.5 times the controller's: the
# gain designed on the nominal arm no longer holds the upright equilibrium (docs/linearization.md).
robot: ../robots/uarm2.yaml
delta: 2.5
duration_s: 5.0
control_period_s: 0.001
substeps: 4
initial_deg: [90, 5]
friction: {viscous: 0.001, coulomb: 0.002}
friction_smoothing_rad_s: 0.01
torque_limit: 50.0
controller:
  type: lqr
  setpoint_deg: [90, 0]
  weights: {q: [100, 100], qd: [1, 1], tau: 1}
