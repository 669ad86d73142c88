# Test robot for the generated-kernel tests: n = 2, the general geometry (docs/spec.md, "Frames"):
# joint 2 turns clockwise (axis -1), both joints have zero offsets, link 1's next joint and link
# 2's COM lie off the links' x axes.
name: tgeom2
gravity: [0.8, -9.7]
joints:
  - name: q1
    actuated: true
    zero_offset_deg: -30
    link: {mass: 1.06, inertia: 0.031, length: [0.26, 0.04], com: 0.12}
  - name: q2
    actuated: false
    axis: -1
    zero_offset_deg: 15
    link: {mass: 0.29, inertia: 0.020, length: 0.29, com: [0.25, -0.03]}
