# J1 and J1-PID (the PID's gain scale matched to the VSC's peak torque case by case) over the
# uncertainty delta and the friction of every joint (x the scenarios' viscous and Coulomb
# friction): 2 x 12 x 10 = 240 cases. `underact sweep sweeps/J1-robustness.yaml` draws the map
# of docs/sweep.md, "J1 and J1-PID over δ × friction".
name: J1-robustness
scenarios: [../scenarios/J1.yaml, ../scenarios/J1-PID.yaml]
axes:
  - key: delta
    range: {from: 0.6, to: 1.7, steps: 12}
  - keys: [friction.viscous, friction.coulomb]
    label: friction_scale
    scale: [0, 1, 2, 5, 10, 20, 50, 100, 200, 500]
figures:
  - heatmap: [delta, friction_scale]
    value: converged
  - heatmap: [delta, friction_scale]
    value: settle_time_s
  - success: delta
