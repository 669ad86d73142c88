# Test robot for the generated-kernel tests: n = 6, passive joints [2, 3, 6].
name: tchain6
gravity: [-3.0, -9.0]
joints:
  - {name: q1, actuated: true, link: {mass: 0.271, inertia: 0.0351, length: 0.406, com: 0.241}}
  - {name: q2, actuated: false, link: {mass: 1.776, inertia: 0.0191, length: 0.378, com: 0.233}}
  - {name: q3, actuated: false, link: {mass: 1.244, inertia: 0.0255, length: 0.436, com: 0.413}}
  - {name: q4, actuated: true, link: {mass: 1.053, inertia: 0.0349, length: 0.124, com: 0.093}}
  - {name: q5, actuated: true, link: {mass: 1.365, inertia: 0.0497, length: 0.429, com: 0.136}}
  - {name: q6, actuated: false, link: {mass: 0.894, inertia: 0.0351, length: 0.109, com: 0.061}}
control:
  controlled: [q6, q2, q3]
