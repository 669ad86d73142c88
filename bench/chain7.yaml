# A 7-link planar chain for the benchmarks: fixed, plausible values for an arm of about 1.7 m
# (masses and lengths falling towards the tip, COMs a little inboard of mid-link, inertias
# about m l² / 12). Joints 1-6 actuated, joint 7 passive (braked). Not a robot of the paper.
name: chain7
gravity: [0.0, -9.81]
joints:
  - name: q1
    actuated: true
    link: {mass: 2.0, inertia: 0.015, length: 0.30, com: 0.14}
  - name: q2
    actuated: true
    link: {mass: 1.8, inertia: 0.012, length: 0.28, com: 0.13}
  - name: q3
    actuated: true
    link: {mass: 1.5, inertia: 0.0085, length: 0.26, com: 0.12}
  - name: q4
    actuated: true
    link: {mass: 1.2, inertia: 0.0058, length: 0.24, com: 0.11}
  - name: q5
    actuated: true
    link: {mass: 0.9, inertia: 0.0036, length: 0.22, com: 0.10}
  - name: q6
    actuated: true
    link: {mass: 0.6, inertia: 0.0020, length: 0.20, com: 0.09}
  - name: q7
    actuated: false
    link: {mass: 0.3, inertia: 0.0008, length: 0.18, com: 0.08}
