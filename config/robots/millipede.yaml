# Robot profile: the project's many-legged body, generated for any even number of legs
# (cpg_ros.body.segments): a rigid trunk of segments, one pair of coxa-femur-tibia legs
# per segment. `millipede` alone has 20 legs; `millipede_<legs>` (e.g. millipede_8,
# millipede_40) any other count: the library has gaits for 8, 10, 12, 20 and 40 legs.
#
# Body frame: x forward, y left, z up, origin at the trunk's centre (the middle segment).
# Design:
#   segment: a box 0.05 x 0.08 x 0.03 m, 0.12 kg, every 0.06 m along the body (the trunk
#     is rigid: its segments are boxes of one body);
#   legs: mounts at y = +-0.04 from the segment's centre, pointing straight out; links
#     coxa 0.015, femur 0.05, tibia 0.06 m (to the foot sphere's centre), foot sphere
#     0.008 m; masses coxa 0.01, femur 0.015, tibia 0.01, foot 0.002 kg (0.037 kg a leg);
#     joints coxa yaw, femur and tibia pitch, 1.5 N m each;
#   standing: trunk 0.06 m above the ground, feet 0.08 m out from the mounts;
#   for 2n legs: body length (rear to front mount) (n - 1) x 0.06 m, mass
#     n x (0.12 + 2 x 0.037) kg: 8 legs 0.18 m, 0.78 kg; 20 legs 0.54 m, 1.94 kg;
#     40 legs 1.14 m, 3.88 kg.
#
# Joint angles are the kinematic convention's (cpg_ros.body.kinematics.InsectLeg: every
# sign 1, zero 0): coxa yaw counter-clockwise seen from above, femur and tibia positive
# raising the link, the tibia angle negative when bent down.
name: millipede
description: the project's many-legged body, a pair of legs per rigid trunk segment
leg_kind: insect
segments:
  pairs: 10
  spacing: 0.06
  mount: [0.0, 0.04, 0.0]
  mount_yaw: 1.5708
  names: ['L{pair}', 'R{pair}']
  joints: ['{leg}_coxa', '{leg}_femur', '{leg}_tibia']
  size: [0.05, 0.08, 0.03]
  mass: 0.12
kinematics:
  coxa: 0.015
  femur: 0.05
  tibia: 0.06
  foot_radius: 0.008
  knee: -1
link_masses: {coxa: 0.01, femur: 0.015, tibia: 0.01, foot: 0.002}
# The generated model's joints (cpg_ros.sim.model): rotor armature (kg m^2), viscous
# damping (N m s/rad) and dry friction (N m) of a small geared motor, the same on every
# joint; not measured on a servo.
joint_dynamics: {armature: 0.01, damping: 0.1, friction_loss: 0.2}
joint_defaults:          # chain order: coxa, femur, tibia
  - {sign: 1, zero: 0.0, range: [-0.8, 0.8], torque: 1.5, kp: 100.0, kd: 2.0}
  - {sign: 1, zero: 0.0, range: [-1.2, 1.4], torque: 1.5, kp: 100.0, kd: 2.0}
  - {sign: 1, zero: 0.0, range: [-2.8, -0.2], torque: 1.5, kp: 100.0, kd: 2.0}
stance:
  body_height: 0.06
  reach_out: 0.08
# Simulation criteria (cpg_ros.sim): fallen below fall_height or beyond 60 deg of roll or
# pitch; a run is accepted with the trunk above accept_height and within accept_tilt all
# along. The acceptance height is 4/7 of the stance's body height for every robot: the
# ratio of the Go2's acceptance limit, 0.16 m, to its 0.28 m stance (issue 11's acceptance
# figures, BENCHMARKS.md section 6); the tilt limit is the Go2's 40 deg.
fall_height: 0.025
accept_height: 0.0343      # m, 4/7 x 0.06
accept_tilt: 40.0          # deg
shaping:
  step_length: 0.06
  swing_height: 0.025
  swing_apex: 0.5
  duty: 0.6
  reach: [0.04, 0.03]
  max_yaw_step: 0.2
