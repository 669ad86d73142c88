# Test robot: tspatial3 with its forward dynamics forced to articulated bodies (the spatial
# ABA): a yaw, a passive pitch about a turned frame, a prismatic slide, products of inertia,
# a tip frame.
name: tabas3
gravity: [0.5, -0.3, -9.81]
tip: {xyz: [0.05, 0.01, 0.02], rpy_deg: [10, -20, 30]}
joints:
  - name: yaw
    actuated: true
    axis: [0, 0, 1]
    link: {mass: 1.5, com: [0.01, -0.02, 0.1], inertia: {ixx: 0.008, iyy: 0.009, izz: 0.002, ixy: 0.0004}}
  - name: pitch
    actuated: false
    origin: {xyz: [0.02, 0, 0.2], rpy_deg: [90, 0, 15]}
    axis: [0, 0.6, 0.8]
    link: {mass: 1.0, com: [0.15, 0.01, 0], inertia: {ixx: 0.001, iyy: 0.008, izz: 0.0085, ixy: 0.0005, iyz: -0.0002}}
  - name: slide
    actuated: true
    type: prismatic
    origin: {xyz: [0.3, 0, 0.01], rpy_deg: [0, -5, 0]}
    axis: [1, 0, 0]
    limits: [0, 0.2]
    link: {mass: 0.5, com: [0.05, 0, 0.01], inertia: {ixx: 0.0002, iyy: 0.0006, izz: 0.0006, ixz: 0.00003}}
