# Test robot for `underact check`: a 3-link arm in the vertical plane whose middle joint
# (elbow) is passive and whose wrist is light, with a weak wrist motor. The coupling index alone
# ranks q_c = (shoulder, elbow) first (q_d = wrist: 5th percentile 0.289 against 0.234), but the
# wrist's 0.8 N·m cannot drive the elbow against gravity (torque authority 5th percentile 0.747
# < 1) and the joint VSC under that choice diverges; q_c = (wrist, elbow) (q_d = shoulder,
# authority 4.68) converges (tests/runtime/cli/check_test.cc, with twrist3-reach.yaml).
name: twrist3
gravity: [0.0, -9.81]
joints:
  - name: shoulder
    actuated: true
    torque_limit: 40.0
    link: {mass: 2.0, inertia: 0.1, length: 0.3, com: 0.15}
  - name: elbow
    actuated: false
    limits_deg: [-90, 90]
    link: {mass: 0.6, inertia: 0.01, length: 0.12, com: 0.06}
  - name: wrist
    actuated: true
    torque_limit: 0.8
    link: {mass: 0.3, inertia: 0.003, length: 0.25, com: 0.12}
