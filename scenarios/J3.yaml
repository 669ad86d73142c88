# J3 (Tables 2 and 3): the three-link arm (joints 1, 2 active, 3 passive) in the vertical plane,
# delta = 1.3; q_c = (q1, q3) (eq. 4). P_c and P_a read as diag(100, 90) and diag(100, 120).
# Paper: brake at 1.22 s, steady-state errors (0.032, 0.086, 0.080) deg.
robot: ../robots/arm3.yaml
delta: 1.3
delta_on: plant   # the true arm is 1.3 x the model (docs/reproduction.md, "The readings chosen")
duration_s: 10.0
control_period_s: 0.001
substeps: 4
initial_deg: [0, 0, 0]
friction: {viscous: 0.001, coulomb: 0.002}
friction_smoothing_rad_s: 0.01
torque_limit: 50.0
controller:
  type: joint_vsc
  setpoint_deg: [90, 45, 45]
  controlled: {gamma: [3, 10], P: [100, 90], eps: 0.1}    # on q_c = (q1, q3)
  braked: {gamma: [5, 5], P: [100, 120], eps: 0.1}        # on q_a = (q1, q2)
  brake: {position_rad: 0.0015, velocity_rad_s: 0.001}
  wrap_after_brake: once   # q~_a wrapped into (-180, 180] once (21) takes over, then continuous
