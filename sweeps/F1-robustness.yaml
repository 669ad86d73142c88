# F1 (the 7-DoF iiwa with its elbow failed, joint VSC, braked) over the uncertainty delta and the
# failed elbow's set-point: 5 x 5 = 25 cases. Where the set-point leaves the forearm away from
# hanging, the driving joint 2 has to swing further, and some runs stop at its limit (their
# diagnosis says so). `underact sweep sweeps/F1-robustness.yaml` draws the map.
name: F1-robustness
scenarios: [../scenarios/F1.yaml]
axes:
  - key: delta
    values: [0.8, 1.0, 1.15, 1.3, 1.5]
  - key: controller.setpoint_deg[3]
    label: elbow_setpoint_deg
    values: [-110, -100, -90, -80, -70]
figures:
  - heatmap: [delta, elbow_setpoint_deg]
    value: converged
  - heatmap: [delta, elbow_setpoint_deg]
    value: brake_times_s[0]
