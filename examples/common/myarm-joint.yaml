# The example arm (myarm.yaml, middle joint passive) under the joint-space VSC with its braking
# sequence: q_c = (elbow, wrist) follows eq. (20) until the elbow is inside the brake window,
# then eq. (21) brings the shoulder and the wrist to their set-points.
#   underact simulate examples/common/myarm-joint.yaml
robot: myarm.yaml
duration_s: 10.0
initial_deg: [-90, 0, 0]
torque_limit: [20, 5]
controller:
  type: joint_vsc
  setpoint_deg: [-60, 30, 0]
  controlled: {gamma: [4, 4], P: [30, 30], eps: 0.1}    # on q_c = (elbow, wrist)
  braked: {gamma: [4, 4], P: [30, 30], eps: 0.1}        # on q_a = (shoulder, wrist)
