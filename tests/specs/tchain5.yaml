# Test robot for the generated-kernel tests: n = 5, passive joints [1, 5].
name: tchain5
gravity: [0.0, 0.0]
joints:
  - {name: q1, actuated: false, link: {mass: 1.425, inertia: 0.0242, length: 0.226, com: 0.141}}
  - {name: q2, actuated: true, link: {mass: 1.016, inertia: 0.0185, length: 0.418, com: 0.298}}
  - {name: q3, actuated: true, link: {mass: 0.639, inertia: 0.0308, length: 0.31, com: 0.274}}
  - {name: q4, actuated: true, link: {mass: 1.513, inertia: 0.018, length: 0.492, com: 0.076}}
  - {name: q5, actuated: false, link: {mass: 0.953, inertia: 0.0391, length: 0.161, com: 0.089}}
control:
  controlled: [q5, q3, q1]
