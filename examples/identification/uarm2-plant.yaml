# The plant of the identification loop (docs/identification.md, "The figure"), as a robot: uarm2
# with 1.3 times its masses and inertias (a scenario's delta: 1.3 on the plant; the COMs and
# lengths unchanged) and the U-ARM's friction (EJ1's: a motor and gearbox on q1, a bearing on
# q2; the breakaway peak and its Stribeck speed are the scenario's, not base parameters).
# `underact identify --truth` takes its base parameters as the truth.
name: uarm2_plant
gravity: [0.0, -9.81]
joints:
  - name: q1
    actuated: true
    link: {mass: 1.378, inertia: 0.0403, length: 0.26, com: 0.12}
    friction: {viscous: 0.05, coulomb: 0.15}
  - name: q2
    actuated: false
    link: {mass: 0.377, inertia: 0.026, length: 0.29, com: 0.25}
    friction: {viscous: 0.002, coulomb: 0.005}
control:
  controlled: [q2]
  cartesian: [x]
