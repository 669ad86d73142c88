# arm6 tracking a sine in x and one of 10 deg in yaw while holding the rest of its pose
# (roll, pitch in degrees; x, y, z in metres), with gravity.
robot: arm6.yaml
duration_s: 2.0
initial_deg: [0, -30, 60, 0, 30, 0]
controller:
  type: cartesian_vsc
  reference:
    - {sine: {amplitude: 0.02, period_s: 1.0, phase_deg: 90}}
    - 0.0
    - {sine: {amplitude: 0, period_s: 1.0}}
    - {sine: {amplitude: 0, period_s: 1.0}}
    - {sine: {amplitude: 0, period_s: 1.0}}
    - {sine: {amplitude: 10, period_s: 1.0, phase_deg: 90}}
  gains: {gamma: 20, P: 50, eps: 0.1}
