# The sensitivity grid of `underact reproduce` (report.md, "Sensitivity"): J1 and C1 rerun with one
# of the choices the paper leaves open changed at a time, around the scenarios' values (delta 1,
# friction x1, 1 ms), far enough to show where the results turn: 2 x (7 + 7 + 5) = 38 cases.
# reproduce reads J1.yaml and C1.yaml from its --scenarios folder; run alone it reads ../scenarios.
name: sensitivity
scenarios: [../scenarios/J1.yaml, ../scenarios/C1.yaml]
combine: one_at_a_time
axes:
  - key: delta
    values: [0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]
  - keys: [friction.viscous, friction.coulomb]   # x the scenarios' viscous and Coulomb friction
    label: friction_scale
    scale: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
  - key: control_period_s
    values: [0.0005, 0.001, 0.002, 0.005, 0.01]
figures:
  - success: delta
