# L1-delta: L1 with the plant's masses and inertias delta = 4 times the controller's: the gain
# designed on the nominal arm no longer holds the upright equilibrium, the arm falls and joint 1
# saturates (docs/linearization.md). L1 still holds at delta = 3.
robot: ../robots/uarm2.yaml
delta: 4.0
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
