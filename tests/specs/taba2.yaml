# tchain2 under another name, generated with --forward-dynamics=aba (the test robots named
# taba* are): the articulated-body forward dynamics where LDL^T is the faster.
name: taba2
gravity: [0.0, -9.81]
joints:
  - {name: q1, actuated: false, link: {mass: 0.783, inertia: 0.0118, length: 0.36, com: 0.045}}
  - {name: q2, actuated: true, link: {mass: 1.165, inertia: 0.0215, length: 0.123, com: 0.072}}
control:
  cartesian: [y]
