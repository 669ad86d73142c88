# Test robot for the generated-kernel tests: n = 4, passive joints q2 and q4, the general
# geometry: axis -1 on q1 only, zero offsets, across offsets of the next joints (none of the COMs).
name: tgeom4
gravity: [0.0, -9.81]
joints:
  - {name: q1, actuated: true, axis: -1, zero_offset_deg: 90, link: {mass: 0.7, inertia: 0.03, length: [0.3, -0.05], com: 0.1}}
  - {name: q2, actuated: false, link: {mass: 0.5, inertia: 0.02, length: [0.25, 0.02], com: 0.12}}
  - {name: q3, actuated: true, zero_offset_deg: -45, link: {mass: 0.4, inertia: 0.015, length: 0.2, com: 0.09}}
  - {name: q4, actuated: false, link: {mass: 0.3, inertia: 0.01, length: [0.15, 0.03], com: 0.07}}
