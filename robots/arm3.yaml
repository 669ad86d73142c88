# Three-link arm of the paper (Table 1, n = 3, Figure 1).
# Joints 1 and 2 actuated, joint 3 passive (braked); q_c = (q1, q3), eq. (4).
name: arm3
gravity: [0.0, -9.81]
joints:
  - name: q1
    actuated: true
    link: {mass: 1.06, inertia: 0.031, length: 0.26, com: 0.12}
  - name: q2
    actuated: true
    link: {mass: 1.06, inertia: 0.031, length: 0.26, com: 0.12}
  - name: q3
    actuated: false
    link: {mass: 0.29, inertia: 0.020, length: 0.29, com: 0.25}
control:
  controlled: [q1, q3]
  cartesian: [x, y]
