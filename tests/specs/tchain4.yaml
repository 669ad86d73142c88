# Test robot for the generated-kernel tests: n = 4, passive joints [2, 4].
name: tchain4
gravity: [0.0, -9.81]
joints:
  - {name: q1, actuated: true, link: {mass: 1.957, inertia: 0.0071, length: 0.443, com: 0.143}}
  - {name: q2, actuated: false, link: {mass: 0.46, inertia: 0.0103, length: 0.223, com: 0.186}}
  - {name: q3, actuated: true, link: {mass: 0.525, inertia: 0.0312, length: 0.356, com: 0.145}}
  - {name: q4, actuated: false, link: {mass: 1.186, inertia: 0.0078, length: 0.124, com: 0.041}}
