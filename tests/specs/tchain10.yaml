# Test robot for the generated-kernel tests: n = 10, passive joints [2, 3, 5, 8, 10]: p = 5,
# so eq. (20)'s M_pd is inverted by elimination with partial pivoting, not the closed form.
name: tchain10
gravity: [0.5, -9.81]
joints:
  - {name: q1, actuated: true, link: {mass: 1.271, inertia: 0.0157, length: 0.302, com: 0.065}}
  - {name: q2, actuated: false, link: {mass: 1.683, inertia: 0.0256, length: 0.329, com: 0.057}}
  - {name: q3, actuated: false, link: {mass: 1.185, inertia: 0.0132, length: 0.187, com: 0.192}}
  - {name: q4, actuated: true, link: {mass: 1.994, inertia: 0.0061, length: 0.401, com: 0.133}}
  - {name: q5, actuated: false, link: {mass: 0.949, inertia: 0.0121, length: 0.336, com: 0.108}}
  - {name: q6, actuated: true, link: {mass: 1.466, inertia: 0.0215, length: 0.147, com: 0.161}}
  - {name: q7, actuated: true, link: {mass: 1.970, inertia: 0.0292, length: 0.315, com: 0.038}}
  - {name: q8, actuated: false, link: {mass: 0.307, inertia: 0.0083, length: 0.429, com: 0.081}}
  - {name: q9, actuated: true, link: {mass: 0.922, inertia: 0.0275, length: 0.210, com: 0.123}}
  - {name: q10, actuated: false, link: {mass: 1.041, inertia: 0.0066, length: 0.305, com: 0.173}}
