# Robot profile: Unitree Go2 (numbers from its public model: joint names, axes, link
# lengths, ranges, torque limits, standing pose, mass). Read by cpg_ros.body.robot_profile;
# the MuJoCo model of cpg_ros.sim.model is generated from it.
#
# Body frame: x forward, y left, z up, origin at the trunk's centre. Joint angles are the
# robot's: q_robot = sign * q_kinematic + zero (see cpg_ros.body.kinematics for the
# kinematic convention; the Go2's joints follow it, so every sign is 1 and every zero 0).
name: unitree_go2
description: Unitree Go2 quadruped (12 joints, 15.2 kg)
mass: 15.2               # kg, the whole robot (the generated model sums to this)
body_length: 0.387       # m, hip to hip: the unit of the "body lengths a stride" figures
trunk:
  size: [0.3762, 0.0935, 0.114]     # m, box (the generated model's trunk)
  mass: 6.921
  com: [0.0211, 0.0, -0.0054]       # m, the trunk's centre of mass (the public model's)
leg_kind: mammal
kinematics:              # for every leg (a leg entry may override any of these)
  thigh: 0.213           # m, hip pitch joint to knee
  calf: 0.213            # m, knee to the foot sphere's centre
  foot_radius: 0.022
  knee: -1               # the calf angle is negative when the knee is bent
link_masses:             # kg, per leg, for the generated model
  hip: 0.678
  thigh: 1.152
  calf: 0.154
  foot: 0.04
# The joints' dynamics, the same on every joint: rotor armature (kg m^2), viscous damping
# (N m s/rad) and dry friction (N m). Those of the Go2's public MuJoCo model: MuJoCo
# Menagerie, unitree_go2/go2.xml (google-deepmind/mujoco_menagerie, commit
# 2ffe3e33bbf5785a4c5a2290dd909b7a051845bf), default class "go2":
# <joint damping="2" armature="0.01" frictionloss="0.2"/>. The generated model
# (cpg_ros.sim.model) takes them, and the output stage's compensation is told them
# (cpg_ros.body.joint_follow).
joint_dynamics: {armature: 0.01, damping: 2.0, friction_loss: 0.2}
# The leg controller the joint targets are for: the project's joint PD (cpg_ros.sim.world,
# kp 100 N m/rad, kd 2 N m s/rad), clipped to the motors' torque limits (the same file's
# motor ctrlrange: 23.7 N m abduction and hip pitch, 45.43 N m knee).
joint_defaults:          # chain order: abduction, hip pitch (thigh), knee (calf)
  - {sign: 1, zero: 0.0, range: [-1.047, 1.047], torque: 23.7, kp: 100.0, kd: 2.0}
  - {sign: 1, zero: 0.0, range: [-1.571, 3.491], torque: 23.7, kp: 100.0, kd: 2.0}
  - {sign: 1, zero: 0.0, range: [-2.723, -0.838], torque: 45.43, kp: 100.0, kd: 2.0}
legs:                    # cell order: pair 1 rearmost; in each pair the left leg first
  - name: RL             # cell 1: left hind
    hip: [-0.1934, 0.0465, 0.0]     # abduction joint on the body
    lateral: 0.0955                  # hip pitch joint this far out (+ left)
    joints:
      - RL_hip_joint
      - {name: RL_thigh_joint, range: [-0.524, 4.538]}
      - RL_calf_joint
  - name: RR             # cell 2: right hind
    hip: [-0.1934, -0.0465, 0.0]
    lateral: -0.0955
    joints:
      - RR_hip_joint
      - {name: RR_thigh_joint, range: [-0.524, 4.538]}
      - RR_calf_joint
  - name: FL             # cell 3: left fore
    hip: [0.1934, 0.0465, 0.0]
    lateral: 0.0955
    joints: [FL_hip_joint, FL_thigh_joint, FL_calf_joint]
  - name: FR             # cell 4: right fore
    hip: [0.1934, -0.0465, 0.0]
    lateral: -0.0955
    joints: [FR_hip_joint, FR_thigh_joint, FR_calf_joint]
stance:
  pose: [0.0, 0.9, -1.8]     # rad, the robot's standing joint angles (for reference)
  body_height: 0.28          # m, trunk origin above the ground
  foot_offset: [0.0, 0.0]    # m, feet (x, outward) from under the hip pitch joints
# Simulation criteria (cpg_ros.sim): fallen below fall_height or beyond 60 deg of roll or
# pitch; a run is accepted with the trunk above accept_height and within accept_tilt all
# along. The acceptance height is 4/7 of the stance's body height for every robot: the
# ratio of the Go2's acceptance limit, 0.16 m, to its 0.28 m stance (issue 11's acceptance
# figures, BENCHMARKS.md section 6); the tilt limit is the Go2's 40 deg.
fall_height: 0.12            # m, the trunk origin below this: fallen
accept_height: 0.16          # m, 4/7 x 0.28 (the acceptance limit of issue 11)
accept_tilt: 40.0            # deg
shaping:                     # defaults for every gait (a gait entry overrides)
  step_length: 0.25          # m, body travel a stride when no velocity is commanded
  swing_height: 0.08         # m, foot lift at mid-swing
  swing_apex: 0.5            # share of the swing at which the foot is highest
  duty: 0.7                  # stance share of the stride
  body_pitch: 0.0            # rad, + nose down: hind stance feet lower, fore higher
  reach: [0.14, 0.08]        # m, largest foot excursion from its stance point (x, y)
  max_yaw_step: 0.5          # rad, largest body turn a stride
# Tuned in MuJoCo (cpg_ros.sim, kp 100, kd 2, 2 ms; bench/locomotion.py): the duty factors
# are above the classic values (trot and pace 0.5) because under this soft PD a stance
# leg sags and the next pair must carry the body before the old one lifts; a slight
# nose-down drawing (body_pitch) counters the nose-up pitch the thigh torques of the
# stance push give the trunk, which otherwise lets the hind feet drag.
gaits:
  walk: {duty: 0.8, step_length: 0.25, swing_height: 0.1, body_pitch: 0.08}
  trot: {duty: 0.7, step_length: 0.3, swing_height: 0.1, body_pitch: 0.08}
  pace: {duty: 0.55, step_length: 0.25, swing_height: 0.1, body_pitch: 0.0}
  bound: {duty: 0.75, step_length: 0.2, swing_height: 0.05}
  pronk: {duty: 0.75, step_length: 0.2, swing_height: 0.05}
  jump: {duty: 0.75, step_length: 0.2, swing_height: 0.05}
  # the Table 4 secondary gaits: the bound's shaping (the gallops are bounds with split
  # pairs, the canter a jump with split pairs, paper §5.2), not tuned; with the default
  # shaping (duty 0.7) the transverse gallop's fore feet touched down 21 % of the stride
  transverse_gallop: {duty: 0.75, step_length: 0.2, swing_height: 0.05}
  rotary_gallop: {duty: 0.75, step_length: 0.2, swing_height: 0.05}
  canter: {duty: 0.75, step_length: 0.2, swing_height: 0.05}
# The closed loop's gains (cpg_ros.body.feedback.gains: the defaults there, these over them).
# posture_pitch_max, the steepest slope along the heading the posture loop levels the trunk
# on: tan 10 deg. At the default tan 20 deg the Go2 levelled on a 20 deg uphill puts its
# hind feet out of reach and the trot slides back (-0.12 m/s, 284 targets out of reach in
# 6 s); at tan 10 deg it climbs at 0.45 m/s of the 0.5 commanded (damping 2, trot at 2
# strides/s). Across (posture_max) the default tan 20 deg: at tan 10 deg the walk fell on
# the 20 deg cross-slope. Tuned with bench/robustness.py (--conditions up20,cross20; the
# matrix of BENCHMARKS.md, "Closed loop").
feedback:
  posture_pitch_max: 0.18
