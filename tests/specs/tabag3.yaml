# Test robot for the generated-kernel tests: n = 3 with every kind of the general geometry (axis
# -1 on q2, zero offsets, across offsets of the next joints and the COMs), its forward dynamics
# forced to the articulated-body algorithm.
name: tabag3
gravity: [-2.0, -9.5]
joints:
  - {name: q1, actuated: true, zero_offset_deg: 20, link: {mass: 0.9, inertia: 0.04, length: [0.3, 0.06], com: [0.14, -0.02]}}
  - {name: q2, actuated: false, axis: -1, zero_offset_deg: -70, link: {mass: 0.6, inertia: 0.025, length: [0.27, -0.04], com: [0.1, 0.03]}}
  - {name: q3, actuated: true, link: {mass: 0.45, inertia: 0.018, length: [0.2, 0.01], com: [0.08, 0.015]}}
