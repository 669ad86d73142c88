# F2 (beyond the paper): tip tracking on the small spatial arm of robots/spatial4.urdf (yaw,
# a passive pitch, a slide along link 2, a roll; the tool 4 cm off the roll axis) in free
# space: no gravity, as for the space manipulator with a failed joint of Papadopoulos and
# Dubowsky. The Cartesian VSC (eq. (12) with the sliding surfaces of (23), (24)) drives the
# tip's (x, y, z) with the three actuators while the passive pitch moves as the dynamics take
# it. The URDF's damping is the plant's friction and its efforts the torque limits.
robot: ../robots/spatial4.urdf
gravity: [0.0, 0.0, 0.0]
delta: 1.3
duration_s: 6.0
control_period_s: 0.001
substeps: 4
initial_deg: [0, 20, 0.1, 30]            # yaw, pitch (deg), slide (m), roll (deg)
controller:
  type: cartesian_vsc
  reference:                               # x, y, z, metres, from where the tip starts
    - {sine: {amplitude: -0.03, period_s: 3.0, phase_deg: 90}}
    - {sine: {amplitude: 0.05, period_s: 3.0, phase_deg: 90}}
    - {sine: {amplitude: 0.02, period_s: 3.0, phase_deg: 90}}
  gains: {gamma: 20, P: 50, eps: 0.1}
