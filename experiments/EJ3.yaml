# EJ3 (Table 5) on the real-time U-ARM controller: scenarios/EJ3.yaml (the arm, its friction and
# tilt, the initial pose, the VSC) run by the modules of §6 against the virtual U-ARM.
# Paper: brake at 3.675 s, steady-state errors (0.057, 0.000) deg.
# Rates, filter, limits and the virtual hardware are ours (docs/uarm.md).
scenario: ../scenarios/EJ3.yaml
duration_s: 8.0                 # the controlled phase; then the safe state
rates_hz: {plant: 10000, encoder: 2000, arm: 1000, actuator: 2000, watchdog: 1000, logger: 50}
priorities: {plant: 90, watchdog: 85, encoder: 80, actuator: 75, arm: 70, logger: 0}
encoder: {velocity_cutoff_hz: 30}
brake_settle_s: 0.02             # hold eq. (20)'s torque while the brake engages
safety:
  watchdog_timeout_s: 0.05      # no completed cycle of encoder, arm or actuator for this long
  stale_encoder_s: 0.05
  position_limit_deg: [[-180, 180], [-160, 160]]
  velocity_limit_deg_s: [720, 1440]
  safe_hold_s: 0.1
virtual_arm:
  counts_per_rev: 6283          # 1 mrad per count (Table 5's errors are multiples of 0.057 deg)
  dac_bits: 12
  full_scale_torque: 5.0        # N·m at the DAC's largest count
  brake_delay_s: 0.01
  substeps: 2                   # RK4 steps per 0.1 ms plant period
