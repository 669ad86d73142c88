# A fully actuated 6R spatial arm (a yaw, two pitches, a wrist roll-pitch-roll) whose x_a is
# the tip's whole pose: the orientation coordinates of the Cartesian law, closed loop
# (tests/runtime/sim/spatial_runs_test.cc, with arm6-pose.yaml). Not compiled in.
name: arm6
gravity: [0.0, 0.0, -9.81]
tip: {xyz: [0.05, 0, 0]}
control: {cartesian: [x, y, z, roll, pitch, yaw]}
joints:
  - {name: j1, actuated: true, axis: [0, 0, 1], link: {mass: 2.0, com: [0, 0, 0.1], inertia: {ixx: 0.02, iyy: 0.02, izz: 0.01}}}
  - {name: j2, actuated: true, origin: {xyz: [0, 0, 0.2]}, axis: [0, 1, 0], link: {mass: 1.5, com: [0.15, 0, 0], inertia: {ixx: 0.002, iyy: 0.012, izz: 0.012}}}
  - {name: j3, actuated: true, origin: {xyz: [0.3, 0, 0]}, axis: [0, 1, 0], link: {mass: 1.0, com: [0.12, 0, 0], inertia: {ixx: 0.001, iyy: 0.006, izz: 0.006}}}
  - {name: j4, actuated: true, origin: {xyz: [0.25, 0, 0]}, axis: [1, 0, 0], link: {mass: 0.5, com: [0.02, 0, 0], inertia: {ixx: 0.0005, iyy: 0.0005, izz: 0.0005}}}
  - {name: j5, actuated: true, origin: {xyz: [0.05, 0, 0]}, axis: [0, 1, 0], link: {mass: 0.4, com: [0.02, 0, 0], inertia: {ixx: 0.0004, iyy: 0.0004, izz: 0.0004}}}
  - {name: j6, actuated: true, origin: {xyz: [0.05, 0, 0]}, axis: [1, 0, 0], link: {mass: 0.2, com: [0.02, 0, 0], inertia: {ixx: 0.0002, iyy: 0.0002, izz: 0.0002}}}
