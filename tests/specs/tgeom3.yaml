# Test robot for the generated-kernel tests: n = 3, passive joint q2, the general geometry:
# axis signs (1, -1, -1), across offsets of the COMs only (no zero offsets, the next joints on
# the links' x axes).
name: tgeom3
gravity: [1.5, -9.0]
joints:
  - {name: q1, actuated: true, link: {mass: 0.267, inertia: 0.0245, length: 0.128, com: [0.03, 0.02]}}
  - {name: q2, actuated: false, axis: -1, link: {mass: 0.964, inertia: 0.0422, length: 0.15, com: [0.049, -0.01]}}
  - {name: q3, actuated: true, axis: -1, torque_limit: 8, link: {mass: 1.329, inertia: 0.0476, length: 0.331, com: 0.143}}
control:
  controlled: [q3, q2]
  cartesian: [y, phi]
