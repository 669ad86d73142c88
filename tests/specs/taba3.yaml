# tchain3 under another name, generated with --forward-dynamics=aba (the test robots named
# taba* are): the articulated-body forward dynamics where LDL^T is the faster.
name: taba3
gravity: [1.5, -9.0]
joints:
  - {name: q1, actuated: true, link: {mass: 0.267, inertia: 0.0245, length: 0.128, com: 0.03}}
  - {name: q2, actuated: false, link: {mass: 0.964, inertia: 0.0422, length: 0.15, com: 0.049}}
  - {name: q3, actuated: true, link: {mass: 1.329, inertia: 0.0476, length: 0.331, com: 0.143}}
control:
  controlled: [q3, q2]
  cartesian: [y, phi]
