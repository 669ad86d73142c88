# 10,000 J1 cases (delta x friction x initial pose) for timing `underact sweep` (bench/README.md):
#   time build/runtime/underact sweep bench/J1-10k.yaml --out /tmp/J1-10k
name: J1-10k
scenario: ../scenarios/J1.yaml
axes:
  - key: delta
    range: {from: 0.8, to: 1.3, steps: 10}
  - keys: [friction.viscous, friction.coulomb]
    label: friction_scale
    scale: [0, 1, 2, 5, 10, 20, 50, 100, 200, 500]
  - key: initial_deg[0]
    uniform: [-60, -30]
  - key: initial_deg[1]
    uniform: [75, 105]
samples: 100
seed: 1
