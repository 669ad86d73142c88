# U-ARM: the two-link underactuated arm of the paper (Table 1, n = 2).
# Joint 1 actuated, joint 2 passive (braked). Vertical plane for J1/J2;
# the Cartesian scenarios and the experiments override gravity to [0, 0].
name: uarm2
gravity: [0.0, -9.81]
joints:
  - name: q1
    actuated: true
    link: {mass: 1.06, inertia: 0.031, length: 0.26, com: 0.12}
  - name: q2
    actuated: false
    link: {mass: 0.29, inertia: 0.020, length: 0.29, com: 0.25}
control:
  controlled: [q2]
  cartesian: [x]
