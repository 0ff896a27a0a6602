# Mechanical cost of transport by gait and speed, measured in MuJoCo (cpg_ros.sim.cost_sweep):
# CoT = sum |tau q_dot| / (m g v) over whole strides (sim/metrics.py). Every point is the
# cheapest of the stride frequencies tried at that commanded speed that reached 90 % of it
# (or, if none did, the cheapest), its `source` the run;
# top_speed is the gait's fastest point (beyond it every run fell or none gained speed).
# Read by cpg_ros.body.gait_choice (GaitChooser); written by `cpg sim --cost-table --write`.
robot: unitree_go2
source: cpg sim --cost-table --robot unitree_go2 --feedback on --write
conditions:
  measured: 2026-12-21 23:54-00:00 UTC, the tree of 553706a with the sweep's rule that a run
    must reach 90 % of its command to be preferred, AMD EPYC 2 cores
  joint_damping:
  - 2.0
  gains: the profile's (kp, kd)
  feedback: on (body.feedback, the profile's gains)
  seconds: 8.0
  frequencies:
  - 1.0
  - 1.5
  - 2.0
  - 2.5
  speed_step: 0.1
  physics: 2 ms
# The hysteresis: the Go2's curves lie within 10-20 % of each other over most speeds; on the
# whole table the chooser changes gait 6 times up and 3 down on a 0.1 -> 1.0 -> 0.1 m/s ramp
# at margin 0.1, 3 times up and twice down at 0.2 (`python bench/gait_speed.py --margins
# 1.0`).
margin: 0.2
# The gaits used: the curves cross within the runs' noise (the canter, the rotary gallop,
# the bound and the jump within 10-20 % of each other below 0.9 m/s), so the cheapest
# changes at every crossing. With cover 0.15 the chooser keeps the fewest gaits within 15 %
# of the cheapest at every speed, the rotary gallop and the trot, and changes once up and
# once down at any margin (the same command); on the ramp in MuJoCo its cost of transport
# was 2-7 % above the cheapest fixed gait's at 0.2 m/s, 12 % above at 0.5 and 7 % below at
# 1.0 (`python bench/gait_speed.py --ramp 1.0 --feedback on`).
cover: 0.15
# The reach: the rotary gallop's top speed is 0.95 m/s (at 2.5 strides/s); a switch to the
# trot (2 strides/s) made there, where the chooser had kept it, fell on the 56 s ramp and
# turned the trunk 70 degrees on the 64 s one (the 60 s ramp passed). Leaving each gait at
# 85 % of its top speed (the rotary gallop at 0.81 m/s, both gaits at 2 strides/s) none of
# the three fell or turned more than 20 degrees (`python bench/gait_speed.py --ramp 1.0
# --ramp-seconds S --feedback on`, S = 56, 60, 64; 2026-12-22).
reach: 0.85
# Where the switch into the rotary gallop begins: cell 1's phase (the left fore leg's, 0 at
# its touch-down; 0.65 is late in its stance). The trot -> rotary gallop switch on the way
# down (at 0.67 m/s), begun wherever the chooser took it, slowed the trunk to 0.42-0.72 of
# the command for a stride (the slowest 0.5 s of the 5 s after it) on six ramps of 50-70 s;
# begun at phase 0.35: 0.41-0.57, 0.45: 0.64-0.70, 0.55: 0.71-0.75, 0.6: 0.75-0.81, 0.65:
# 0.79-0.84, 0.7: 0.75-0.83, 0.75: 0.66-0.80 (`python bench/gait_speed.py --ramp 1.0
# --ramp-seconds S --feedback on --switch-phase rotary_gallop=P`, S = 50, 54, ..., 70;
# 2026-12-22; on the 56, 60 and 64 s ramps 0.78-0.83 at 0.65, 0.30-0.73 at once). The
# switch up into the trot starts at once: at 0.55 it slowed less offline (0.84-0.90 on nine
# ramps, 0.69-0.90 at once; `--switch-phase rotary_gallop=0.65,trot=0.55`) but one of eight
# ramps over ROS then fell in the trot at the top (`python bench/gait_speed_ros.py`).
switch_phase:
  rotary_gallop: 0.65
gaits:
  pronk:
    top_speed: 0.5421
    points:
    - speed: 0.1072
      cot: 5.9845
      stride_frequency: 2.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.1882
      cot: 3.9298
      stride_frequency: 1.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 1.5 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2976
      cot: 3.7873
      stride_frequency: 2.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3735
      cot: 3.6707
      stride_frequency: 2.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.3924
      cot: 3.8352
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.4376
      cot: 3.4319
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.4653
      cot: 3.3908
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.5297
      cot: 3.2614
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.5421
      cot: 3.8048
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
  pace:
    top_speed: 0.6459
    points:
    - speed: 0.0555
      cot: 21.6141
      stride_frequency: 1.5
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 1.5 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.1393
      cot: 11.2529
      stride_frequency: 2.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2342
      cot: 9.9714
      stride_frequency: 2.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2.5 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3602
      cot: 5.5015
      stride_frequency: 2.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.403
      cot: 5.8464
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5229
      cot: 6.4455
      stride_frequency: 2.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2.5 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.5523
      cot: 6.6276
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2.5 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.6459
      cot: 5.8101
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2.5 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
  bound:
    top_speed: 0.8419
    points:
    - speed: 0.0921
      cot: 7.5348
      stride_frequency: 2.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.1912
      cot: 4.375
      stride_frequency: 2.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.3022
      cot: 3.3236
      stride_frequency: 2.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.4036
      cot: 3.2351
      stride_frequency: 2.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.5
      cot: 3.3458
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5635
      cot: 2.8127
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.6545
      cot: 2.6232
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.7569
      cot: 2.9005
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2.5 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.8419
      cot: 2.6697
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
  trot:
    top_speed: 1.129
    points:
    - speed: 0.101
      cot: 3.7856
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.2008
      cot: 2.8694
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.301
      cot: 4.5387
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3783
      cot: 4.5662
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.5048
      cot: 4.061
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.6053
      cot: 4.0842
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.6869
      cot: 3.542
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.7616
      cot: 3.2363
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.8443
      cot: 2.956
      stride_frequency: 2.0
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
    - speed: 0.9154
      cot: 3.1105
      stride_frequency: 2.0
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 1,0,0 --seconds
        8 --feedback on
    - speed: 0.9967
      cot: 3.2514
      stride_frequency: 2.0
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 1.1,0,0 --seconds
        8 --feedback on
    - speed: 1.1117
      cot: 3.5037
      stride_frequency: 2.5
      command: 1.2
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2.5 --cmd-vel 1.2,0,0 --seconds
        8 --feedback on
    - speed: 1.129
      cot: 3.7202
      stride_frequency: 2.5
      command: 1.3
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2.5 --cmd-vel 1.3,0,0 --seconds
        8 --feedback on
  jump:
    top_speed: 0.8492
    points:
    - speed: 0.1028
      cot: 5.292
      stride_frequency: 2.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.2014
      cot: 4.6249
      stride_frequency: 2.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2728
      cot: 3.1381
      stride_frequency: 2.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3969
      cot: 3.609
      stride_frequency: 2.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.4789
      cot: 3.8245
      stride_frequency: 2.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5408
      cot: 2.8491
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.671
      cot: 3.5002
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.7431
      cot: 3.0639
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.7882
      cot: 3.049
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
    - speed: 0.8492
      cot: 3.2176
      stride_frequency: 2.5
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 1,0,0 --seconds
        8 --feedback on
  walk:
    top_speed: 0.8608
    points:
    - speed: 0.1036
      cot: 5.9411
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.2072
      cot: 4.0507
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2872
      cot: 3.1719
      stride_frequency: 1.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.4015
      cot: 5.5122
      stride_frequency: 2.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.499
      cot: 4.9669
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5459
      cot: 4.8124
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.698
      cot: 4.8922
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.5 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.8012
      cot: 4.2251
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.5 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.8608
      cot: 4.0607
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
  transverse_gallop:
    top_speed: 0.6641
    points:
    - speed: 0.1035
      cot: 2.776
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1 --cmd-vel 0.1,0,0
        --seconds 8 --feedback on
    - speed: 0.1996
      cot: 2.3026
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1 --cmd-vel 0.2,0,0
        --seconds 8 --feedback on
    - speed: 0.2983
      cot: 2.7089
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1.5 --cmd-vel 0.3,0,0
        --seconds 8 --feedback on
    - speed: 0.3609
      cot: 2.8774
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1.5 --cmd-vel 0.4,0,0
        --seconds 8 --feedback on
    - speed: 0.4817
      cot: 3.379
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2 --cmd-vel 0.5,0,0
        --seconds 8 --feedback on
    - speed: 0.5841
      cot: 3.3239
      stride_frequency: 2.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2.5 --cmd-vel 0.6,0,0
        --seconds 8 --feedback on
    - speed: 0.6392
      cot: 3.4607
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2.5 --cmd-vel 0.7,0,0
        --seconds 8 --feedback on
    - speed: 0.6641
      cot: 3.2833
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2.5 --cmd-vel 0.8,0,0
        --seconds 8 --feedback on
  rotary_gallop:
    top_speed: 0.9496
    points:
    - speed: 0.0998
      cot: 2.3807
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1 --cmd-vel 0.1,0,0
        --seconds 8 --feedback on
    - speed: 0.1959
      cot: 2.1155
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1 --cmd-vel 0.2,0,0
        --seconds 8 --feedback on
    - speed: 0.2968
      cot: 2.7596
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.3,0,0
        --seconds 8 --feedback on
    - speed: 0.3634
      cot: 2.9178
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.4,0,0
        --seconds 8 --feedback on
    - speed: 0.4849
      cot: 3.5677
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.5,0,0
        --seconds 8 --feedback on
    - speed: 0.5494
      cot: 3.0315
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.6,0,0
        --seconds 8 --feedback on
    - speed: 0.6354
      cot: 2.7723
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.7,0,0
        --seconds 8 --feedback on
    - speed: 0.735
      cot: 2.966
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.8,0,0
        --seconds 8 --feedback on
    - speed: 0.7953
      cot: 2.8718
      stride_frequency: 2.0
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.9,0,0
        --seconds 8 --feedback on
    - speed: 0.8789
      cot: 2.665
      stride_frequency: 2.5
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.5 --cmd-vel 1,0,0
        --seconds 8 --feedback on
    - speed: 0.9496
      cot: 2.857
      stride_frequency: 2.5
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.5 --cmd-vel 1.1,0,0
        --seconds 8 --feedback on
  canter:
    top_speed: 0.6062
    points:
    - speed: 0.1012
      cot: 2.0796
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.2
      cot: 2.4616
      stride_frequency: 1.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.3009
      cot: 2.525
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3819
      cot: 2.755
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.4597
      cot: 3.056
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5886
      cot: 3.6082
      stride_frequency: 2.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 2.5 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.6062
      cot: 3.7999
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 2.5 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
