# Robot profile: the project's hexapod, coxa-femur-tibia legs (18 joints, 4.1 kg). Its own
# design (no real robot): a servo hexapod of the size of the 8 N m smart-servo kits. Read
# by cpg_ros.body.robot_profile; the MuJoCo model of cpg_ros.sim.model is generated from
# it.
#
# Body frame: x forward, y left, z up, origin at the trunk's centre. Design:
#   trunk: a box 0.36 x 0.18 x 0.06 m, 2.0 kg (battery and electronics), centre of mass at
#     its centre;
#   legs: mounts 0.15 m apart along the body (x = -0.15, 0, 0.15; y = +-0.08), pointing
#     out at 55 deg (fore, forward of sideways), 90 deg (middle) and 125 deg (hind) from
#     the body's x axis; links coxa 0.05, femur 0.12, tibia 0.16 m (tibia to the foot
#     sphere's centre), foot sphere 0.015 m; masses coxa 0.10, femur 0.15, tibia 0.08,
#     foot 0.02 kg (0.35 kg a leg, with its servos);
#   joints: coxa yaw, femur and tibia pitch; 8 N m each;
#   standing: body 0.12 m above the ground, feet 0.18 m out from the mounts (horizontal):
#     a support hexagon 0.51 m long and 0.45-0.52 m wide;
#   total: 2.0 + 6 x 0.35 = 4.1 kg; body length (hind to fore mount) 0.30 m.
#
# Joint angles are the robot's (q_robot = sign * q_kinematic + zero; the kinematic
# convention is cpg_ros.body.kinematics.InsectLeg's):
#   coxa: positive swings the foot forward on both sides (mirrored servos: sign -1 on the
#     left, where the kinematic yaw, counter-clockwise seen from above, swings it back);
#   femur: positive raises the femur (as the kinematic convention);
#   tibia: 0 with the tibia at a right angle to the femur, positive folding it in (sign -1,
#     zero -pi/2 against the kinematic angle, which is negative when bent down).
name: hexapod
description: the project's coxa-femur-tibia hexapod (18 joints, 4.1 kg)
mass: 4.1
body_length: 0.30          # m, hind to fore mount: the unit of "body lengths a stride"
trunk:
  size: [0.36, 0.18, 0.06]
  com: [0.0, 0.0, 0.0]
leg_kind: insect
kinematics:
  coxa: 0.05
  femur: 0.12
  tibia: 0.16
  foot_radius: 0.015
  knee: -1
link_masses: {coxa: 0.10, femur: 0.15, tibia: 0.08, foot: 0.02}
# The generated model's joints (cpg_ros.sim.model): rotor armature (kg m^2), viscous
# damping (N m s/rad) and dry friction (N m) of a small geared motor, the same on every
# joint; not measured on a servo.
joint_dynamics: {armature: 0.01, damping: 0.1, friction_loss: 0.2}
joint_defaults:          # chain order: coxa, femur, tibia
  - {sign: 1, zero: 0.0, range: [-0.9, 0.9], torque: 8.0, kp: 100.0, kd: 2.0}
  - {sign: 1, zero: 0.0, range: [-1.2, 1.4], torque: 8.0, kp: 100.0, kd: 2.0}
  - {sign: -1, zero: -1.5708, range: [-1.3, 1.3], torque: 8.0, kp: 100.0, kd: 2.0}
legs:                    # cell order: pair 1 rearmost; in each pair the left leg first
  - name: LH
    mount: [-0.15, 0.08, 0.0]
    mount_yaw: 2.1817    # 125 deg
    joints: [{name: LH_coxa, sign: -1}, LH_femur, LH_tibia]
  - name: RH
    mount: [-0.15, -0.08, 0.0]
    mount_yaw: -2.1817
    joints: [RH_coxa, RH_femur, RH_tibia]
  - name: LM
    mount: [0.0, 0.08, 0.0]
    mount_yaw: 1.5708
    joints: [{name: LM_coxa, sign: -1}, LM_femur, LM_tibia]
  - name: RM
    mount: [0.0, -0.08, 0.0]
    mount_yaw: -1.5708
    joints: [RM_coxa, RM_femur, RM_tibia]
  - name: LF
    mount: [0.15, 0.08, 0.0]
    mount_yaw: 0.9599    # 55 deg
    joints: [{name: LF_coxa, sign: -1}, LF_femur, LF_tibia]
  - name: RF
    mount: [0.15, -0.08, 0.0]
    mount_yaw: -0.9599
    joints: [RF_coxa, RF_femur, RF_tibia]
stance:
  body_height: 0.12
  reach_out: 0.18
# Simulation criteria (cpg_ros.sim): fallen below fall_height or beyond 60 deg of roll or
# pitch; a run is accepted with the trunk above accept_height and within accept_tilt all
# along. The acceptance height is 4/7 of the stance's body height for every robot: the
# ratio of the Go2's acceptance limit, 0.16 m, to its 0.28 m stance (issue 11's acceptance
# figures, BENCHMARKS.md section 6); the tilt limit is the Go2's 40 deg.
fall_height: 0.05
accept_height: 0.0686      # m, 4/7 x 0.12
accept_tilt: 40.0          # deg
shaping:
  step_length: 0.2
  swing_height: 0.05
  swing_apex: 0.5
  duty: 0.6
  reach: [0.12, 0.08]
  max_yaw_step: 0.5
# Tuned in MuJoCo (cpg_ros.sim, kp 100, kd 2, 2 ms; bench/locomotion.py --robot hexapod).
# The gaits with single-side (pace) or all-legs (pronk) swing need a high duty factor: the
# body drops or rolls while the feet are up, and a short swing keeps that small. The
# pace's slightly wider stance (stance_width) keeps it from turning.
gaits:
  tripod: {duty: 0.55}
  metachronal: {duty: 0.75}
  rolling_tripod: {duty: 0.6}
  lurch: {duty: 0.6}
  caterpillar: {duty: 0.6}
  inchworm: {duty: 0.85}
  pronk: {duty: 0.9, swing_height: 0.05}
  pace: {duty: 0.85, swing_height: 0.05, stance_width: 0.05}
