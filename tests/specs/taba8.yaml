# tchain8 under another name, generated with --forward-dynamics=aba (the test robots named
# taba* are): the articulated-body forward dynamics where LDL^T is the faster.
name: taba8
gravity: [0.0, -9.81]
joints:
  - {name: q1, actuated: true, link: {mass: 0.865, inertia: 0.0305, length: 0.481, com: 0.338}}
  - {name: q2, actuated: false, link: {mass: 1.128, inertia: 0.0328, length: 0.37, com: 0.039}}
  - {name: q3, actuated: true, link: {mass: 1.819, inertia: 0.0401, length: 0.45, com: 0.363}}
  - {name: q4, actuated: false, link: {mass: 0.906, inertia: 0.023, length: 0.141, com: 0.097}}
  - {name: q5, actuated: true, link: {mass: 0.312, inertia: 0.008, length: 0.184, com: 0.047}}
  - {name: q6, actuated: false, link: {mass: 0.812, inertia: 0.0074, length: 0.1, com: 0.032}}
  - {name: q7, actuated: true, link: {mass: 0.383, inertia: 0.0214, length: 0.11, com: 0.099}}
  - {name: q8, actuated: false, link: {mass: 1.305, inertia: 0.0117, length: 0.201, com: 0.083}}
