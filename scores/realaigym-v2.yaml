# The default criteria of `underact score` (docs/score.md): the robustness criteria of DFKI's
# RealAIGym double-pendulum leaderboard (v2), each varied alone over 21 steps and scored as the
# share of successful runs; the total is their mean. Beside each range, the leaderboard's own
# where this file differs (its units or its arm's).
name: realaigym-v2
steps: 21
success:
  max_task_error_m: 0.005   # a Cartesian run succeeds with its largest task error below 5 mm
                            # (the leaderboard's tasks are joint-space swing-ups: no original)
criteria:
  model:                    # each link's mass, inertia and COM alone, x 0.75 .. 1.25 (as the
    factor: {from: 0.75, to: 1.25}   # leaderboard), on the side delta_on names
    viscous: {from: -0.1, to: 0.1}   # N·m·s/rad added to each joint's plant friction (as the
                                     # leaderboard's ±0.1; clamped at zero friction: the
                                     # controllers have no friction model, so the error is the
                                     # plant's friction beside the scenario's)
    coulomb: {from: -0.2, to: 0.2}   # N·m, likewise (the leaderboard's ±0.2)
  velocity_noise: {from: 0, to: 28.6478897565412}  # sigma, deg/s: the leaderboard's 0 .. 0.5 rad/s
  torque_noise: {from: 0, to: 1.1}           # sigma, N·m (as the leaderboard)
  torque_response: {from: 0.1, to: 2.0}      # k of tau = tau_prev + k (tau_des - tau_prev) (as the leaderboard)
  delay: {from: 0, to: 0.04}                 # s (as the leaderboard), in whole control periods:
                                             # 0 .. 40 at 1 kHz, 2 per step
  perturbation:             # 50 profiles (as the leaderboard), seeds 1 .. 50: per joint 3
    profiles: 50            # Gaussian pulses, 1 s apart, widths 0.05 .. 0.1 s, heights
    pulses: 3               # 0.1 .. 1.0 N·m with either sign (the leaderboard's profile
    min_gap_s: 1.0          # generator's defaults), centred in the first 80 % of the run
    width_min_s: 0.05
    width_max_s: 0.1
    amplitude_min: 0.1
    amplitude_max: 1.0
