# A 3-link arm whose middle joint is passive (braked): the example arm of examples/.
# q_c = (elbow, wrist): the passive elbow and the wrist. `underact check myarm.yaml` ranks it
# first (coupling index of M_pd, 5th percentile 0.057, against 0.043 for the default
# (shoulder, elbow), which is weak); under gravity this choice converges and the default diverges.
name: myarm
gravity: [0.0, -9.81]
joints:
  - name: shoulder
    actuated: true
    torque_limit: 20.0
    link: {mass: 1.2, inertia: 0.035, length: 0.30, com: 0.14}
  - name: elbow
    actuated: false
    link: {mass: 0.8, inertia: 0.020, length: 0.25, com: 0.11}
  - name: wrist
    actuated: true
    torque_limit: 5.0
    link: {mass: 0.3, inertia: 0.004, length: 0.12, com: 0.06}
control:
  controlled: [elbow, wrist]
