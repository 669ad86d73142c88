# J2 (Tables 2 and 3): J1 with the model error delta = 1.3.
# Paper: brake at 1.06 s, steady-state errors (0.000, -0.053) deg.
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
  type: joint_vsc
  setpoint_deg: [90, 0]
  controlled: {gamma: 12, P: 25, eps: 0.1}   # q_c = (q2): eqs. (18) (19) (20)
  braked: {gamma: 12, P: 25, eps: 0.1}       # q_a = (q1) once q2 is braked: eq. (21)
  brake: {position_rad: 0.0015, velocity_rad_s: 0.001}
  wrap_after_brake: once   # q~_a wrapped into (-180, 180] once (21) takes over, then continuous
