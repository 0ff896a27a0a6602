# Robot profile: Gymnasium's Ant (envs/mujoco/assets/ant.xml), a body this project did not
# design. The model is that file, loaded from the installed gymnasium package (found
# without importing it: `pip install --no-deps gymnasium` is enough); only the physics
# step is set to 2 ms (the file's is 10 ms, RK4 kept). Without gymnasium the profile loads,
# but `cpg sim` and the tests that need the model say so and stop.
#
# The Ant: a torso sphere (radius 0.25 m) at the body origin, four legs along the
# diagonals, each a rigid link from the centre to the hip (0.2, 0.2 m out), a hip joint
# `hip_i` (yaw about z, +-30 deg), a 0.283 m link to the ankle joint `ankle_i` (pitch about
# the horizontal axis across the leg, 30-70 deg of bend), then a 0.566 m lower leg whose
# capsule end (radius 0.08 m) is the foot. Motors: gear 150, control +-1 (150 N m).
# Joint armature 1 kg m^2 and damping 1 N m s/rad on every joint (the file's). Mass
# 0.91 kg in all (density 5 over the capsules).
#
# Gymnasium's body names do not say which leg is where: with x forward (the direction its
# reward counts), `front_left_leg` (aux_1, hip_1, ankle_1) is the left fore leg,
# `front_right_leg` (aux_2) the left HIND leg, `back_leg` (aux_3) the right hind and
# `right_back_leg` (aux_4) the right fore. In cell order (pair 1 rearmost, left first):
# hip_2/ankle_2, hip_3/ankle_3, hip_1/ankle_1, hip_4/ankle_4.
#
# Conventions against cpg_ros.body.kinematics.YawPitchLeg (q_robot = sign * q_kin +
# zero): the hips turn about +z on every leg (sign 1, zero 0: the mount direction is the
# leg's diagonal, 45, 135, -135, -45 deg). The ankle axes are -x+y (legs 1 and 3) and +x+y
# (2 and 4): a positive ankle angle lowers the foot of the fore legs (1, 4; sign -1, range
# 30..70 deg) and raises it on the hind legs (2, 3; sign 1, range -70..-30 deg). Zeros
# are 0: at ankle 0 the lower leg is horizontal, as the kinematic convention's.
#
# Gains: the Go2's kp 100 / kd 2 leave the Ant's joints (armature 1 kg m^2, damping 1) a
# 1.6 Hz spring with a damping ratio of 0.15: in a 10 s trot they stay 0.12 rad RMS from
# their targets (the Ant then flings itself forward, faster than with these gains, its feet
# down 28 % of the time). Recommended here: kp 400, kd 30 (3.2 Hz, damping ratio 0.8;
# 0.02-0.04 rad RMS); `cpg sim` and the bench take the profile's gains
# (BENCHMARKS.md section 7 has both).
name: gym_ant
description: Gymnasium's Ant (ant.xml of the installed gymnasium; 8 joints, 0.91 kg)
mass: 0.91
body_length: 0.4           # m, hip to hip (fore to hind hip joint)
leg_kind: yaw_pitch
mjcf:
  package: gymnasium
  file: envs/mujoco/assets/ant.xml
kinematics:
  coxa: 0.2828427           # hip joint to ankle joint (0.2, 0.2 m)
  tibia: 0.5656854          # ankle joint to the capsule end (0.4, 0.4 m)
  foot_radius: 0.08        # the capsule's radius
joint_defaults:            # chain order: hip (yaw), ankle (pitch)
  - {sign: 1, zero: 0.0, range: [-0.5236, 0.5236], torque: 150.0, kp: 400.0, kd: 30.0}
  - {sign: 1, zero: 0.0, range: [-1.2217, -0.5236], torque: 150.0, kp: 400.0, kd: 30.0}
legs:
  - name: left_hind        # gymnasium's front_right_leg
    mount: [-0.2, 0.2, 0.0]
    mount_yaw: 2.35619
    foot_geom: right_ankle_geom
    joints: [hip_2, ankle_2]
  - name: right_hind       # back_leg
    mount: [-0.2, -0.2, 0.0]
    mount_yaw: -2.35619
    foot_geom: third_ankle_geom
    joints: [hip_3, ankle_3]
  - name: left_fore        # front_left_leg
    mount: [0.2, 0.2, 0.0]
    mount_yaw: 0.78540
    foot_geom: left_ankle_geom
    joints: [hip_1, {name: ankle_1, sign: -1, range: [0.5236, 1.2217]}]
  - name: right_fore       # right_back_leg
    mount: [0.2, -0.2, 0.0]
    mount_yaw: -0.78540
    foot_geom: fourth_ankle_geom
    joints: [hip_4, {name: ankle_4, sign: -1, range: [0.5236, 1.2217]}]
stance:
  body_height: 0.5         # torso centre above the ground (ankles at 48 deg)
# Simulation criteria (cpg_ros.sim): fallen below fall_height or beyond 60 deg of roll or
# pitch; a run is accepted with the trunk above accept_height and within accept_tilt all
# along. The acceptance height is 4/7 of the stance's body height for every robot: the
# ratio of the Go2's acceptance limit, 0.16 m, to its 0.28 m stance (issue 11's acceptance
# figures, BENCHMARKS.md section 6); the tilt limit is the Go2's 40 deg.
fall_height: 0.27          # the torso sphere (radius 0.25) nearly on the ground
accept_height: 0.286       # m, 4/7 x 0.5
accept_tilt: 40.0          # deg
shaping:
  step_length: 0.4
  swing_height: 0.08
  duty: 0.6
  reach: [0.25, 0.2]
  max_yaw_step: 0.5
# Tuned in MuJoCo with the recommended gains (bench/locomotion.py --robot gym_ant): the
# two-joint legs cannot draw a straight stance line (the foot keeps the target's direction
# and height, its reach follows), so the feet slip and a longer step is needed for the
# same travel.
gaits:
  trot: {duty: 0.7, step_length: 0.6}
  walk: {duty: 0.6, step_length: 0.6}
