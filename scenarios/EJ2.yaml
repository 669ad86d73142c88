# EJ2 (Table 5): the real U-ARM in the horizontal plane, joint 1 with a large static friction,
# the table slightly tilted. Initial (-37, -53) deg, set-point (0, 0).
# Paper: brake at 1.025 s, steady-state errors (-0.057, -0.343) deg.
# The paper gives neither friction, tilt nor gains: the values here are ours (docs/uarm.md, "The
# virtual U-ARM"); experiments/EJ2.yaml runs this on the real-time controller.
robot: ../robots/uarm2.yaml
gravity: [0.0, 0.0]                       # horizontal plane (§6)
delta: 1.0
duration_s: 8.0
control_period_s: 0.001
substeps: 4
initial_deg: [-37, -53]
friction:
  - {viscous: 0.05, coulomb: 0.15, static: 0.3, stribeck_rad_s: 0.02}   # joint 1: motor + gearbox
  - {viscous: 0.002, coulomb: 0.005}                                  # joint 2: a bearing
friction_smoothing_rad_s: 0.001
torque_limit: 5.0
tolerance: {angle_deg: 0.5}              # settled: every joint within 0.5 deg (encoder: 1 mrad)
disturbance:
  tilt: {angle_deg: 0.5, direction_deg: -90}   # the table is not perfectly levelled
controller:
  type: joint_vsc
  setpoint_deg: [0, 0]
  controlled: {gamma: 12, P: 25, eps: 0.1}   # q_c = (q2): eqs. (18) (19) (20)
  braked: {gamma: 12, P: 25, eps: 0.1}       # q_a = (q1) once q2 is braked: eq. (21)
  brake: {position_rad: 0.004, velocity_rad_s: 0.02}   # 4 counts of the 1 mrad encoder
