# The KUKA LBR iiwa 7 of iiwa7.urdf with its joint 4 failed (passive, braked; the URDF has no
# transmission for it), and the q_c that `underact check robots/iiwa7.urdf` recommends: joint 2
# (the shoulder pitch) is the one driving joint, the other five active joints and the failed
# elbow are controlled (eq. (20)), then the six active joints once the elbow is braked (eq. (21)).
# This file is the robot compiled into the runtime as `iiwa7`; the URDF alone is read with the
# default q_c (the five actuated joints nearest the base), which `check` ranks last but one.
urdf: iiwa7.urdf
control:
  controlled: [lbr_iiwa_joint_1, lbr_iiwa_joint_3, lbr_iiwa_joint_5, lbr_iiwa_joint_6,
               lbr_iiwa_joint_7, lbr_iiwa_joint_4]
