# uarm2 (Table 1) under another name, generated with --bake for the --bake tests.
name: tbaked2
gravity: [0.0, -9.81]
joints:
  - name: q1
    actuated: true
    link: {mass: 1.06, inertia: 0.031, length: 0.26, com: 0.12}
  - name: q2
    actuated: false
    link: {mass: 0.29, inertia: 0.020, length: 0.29, com: 0.25}
