# Test robot for the generated-kernel tests: n = 7, passive joints [1, 4, 7].
name: tchain7
gravity: [0.0, -9.81]
joints:
  - {name: q1, actuated: false, link: {mass: 0.502, inertia: 0.0103, length: 0.124, com: 0.1}}
  - {name: q2, actuated: true, link: {mass: 0.433, inertia: 0.0161, length: 0.256, com: 0.226}}
  - {name: q3, actuated: true, link: {mass: 0.345, inertia: 0.0252, length: 0.32, com: 0.285}}
  - {name: q4, actuated: false, link: {mass: 1.675, inertia: 0.0439, length: 0.211, com: 0.099}}
  - {name: q5, actuated: true, link: {mass: 0.846, inertia: 0.0448, length: 0.483, com: 0.09}}
  - {name: q6, actuated: true, link: {mass: 0.517, inertia: 0.0154, length: 0.193, com: 0.104}}
  - {name: q7, actuated: false, link: {mass: 1.26, inertia: 0.0168, length: 0.102, com: 0.054}}
