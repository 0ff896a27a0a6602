# Mechanical cost of transport by gait and speed, measured in MuJoCo (cpg_ros.sim.cost_sweep):
# CoT = sum |tau q_dot| / (m g v) over whole strides (sim/metrics.py). Every point is the
# cheapest of the stride frequencies tried at that commanded speed that reached 90 % of it
# (or, if none did, the cheapest), its `source` the run;
# top_speed is the gait's fastest point (beyond it every run fell or none gained speed).
# Read by cpg_ros.body.gait_choice (GaitChooser); written by `cpg sim --cost-table --write`.
robot: unitree_go2
source: cpg sim --cost-table --robot unitree_go2 --feedback on --write
conditions:
  measured: 2026-12-22 12:06-12:21 UTC, the tree of bea263b with cost_sweep.FREQUENCIES as
    listed here (1.75 and 2.25 strides/s added), AMD EPYC 2 cores
  joint_damping:
  - 2.0
  gains: the profile's (kp, kd)
  feedback: on (body.feedback, the profile's gains)
  seconds: 8.0
  frequencies:
  - 1.0
  - 1.5
  - 1.75
  - 2.0
  - 2.25
  - 2.5
  speed_step: 0.1
  physics: 2 ms
# The hysteresis: the Go2's curves lie within 10-20 % of each other over most speeds; on the
# whole table the chooser changes gait 6 times up and 6 down on a 0.1 -> 1.0 -> 0.1 m/s ramp
# at margin 0.05, 3 times up and twice down at 0.1 and at 0.2 (`python bench/gait_speed.py
# --margins 1.0`).
margin: 0.2
# The gaits used: the curves cross within the runs' noise (the canter, the rotary gallop,
# the bound and the jump within 10-20 % of each other below 0.9 m/s), so the cheapest
# changes at every crossing. With cover 0.15 the chooser keeps the fewest gaits within 15 %
# of the cheapest at every speed, the rotary gallop and the trot (the trot only past the
# rotary gallop's top speed, 1.009 m/s), and changes at most once each way at margin
# 0.15-0.3 (the same command).
cover: 0.15
# The reach: each gait is left at 0.85 of its top speed (the rotary gallop at 0.86 m/s). At
# its top speed the rotary gallop is the cheapest gait at 1.0 m/s (2.83 at 1.009 m/s, on
# steps longer than its reach, against the trot's 3.10 at 0.92), and with reach 1.0 it
# played the whole ramp to 1.0 m/s: offline on the 56 and 60 s ramps it did not fall and
# cost 2.79-2.80 at 1.0 m/s, but over ROS one of four ramps fell in it at 0.91 m/s
# (`python bench/gait_speed_ros.py`; the table before this one, 1-2.5 strides/s in steps of
# 0.5, fell offline on one of three ramps switching at the rotary gallop's top speed).
# With 0.85 none of nine ramps offline or sixteen over ROS fell (`python bench/gait_speed.py
# --ramp 1.0 --ramp-seconds S --feedback on`; 2026-12-22).
reach: 0.85
# Where a switch into the rotary gallop begins: cell 1's phase (the left fore leg's, 0 at
# its touch-down; 0.65 is late in its stance). Measured on the table before this one: the
# trot -> rotary gallop switch on the way down (at 0.67 m/s), begun wherever the chooser took
# it, slowed the trunk to 0.42-0.72 of the command for a stride (the slowest 0.5 s of the 5 s
# after it) on six ramps of 50-70 s; begun at phase 0.35: 0.41-0.57, 0.45: 0.64-0.70, 0.55:
# 0.71-0.75, 0.6: 0.75-0.81, 0.65: 0.79-0.84, 0.7: 0.75-0.83, 0.75: 0.66-0.80 (`python
# bench/gait_speed.py --ramp 1.0 --ramp-seconds S --feedback on --switch-phase
# rotary_gallop=P`, S = 50, 54, ..., 70; 2026-12-22). The switch into the trot starts at
# once: at 0.55 it slowed less offline (0.84-0.90 on nine ramps, 0.69-0.90 at once) but one
# of eight ramps over ROS then fell in the trot at the top (`python bench/gait_speed_ros.py`).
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
    - speed: 0.2074
      cot: 3.664
      stride_frequency: 1.75
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 1.75 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2846
      cot: 3.0628
      stride_frequency: 1.75
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 1.75 --cmd-vel 0.3,0,0 --seconds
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
    top_speed: 0.555
    points:
    - speed: 0.0752
      cot: 19.6447
      stride_frequency: 2.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.1523
      cot: 11.7133
      stride_frequency: 2.25
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2.25 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2179
      cot: 7.7646
      stride_frequency: 2.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3617
      cot: 7.3368
      stride_frequency: 2.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2.5 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.3845
      cot: 6.2699
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.555
      cot: 5.1924
      stride_frequency: 2.25
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2.25 --cmd-vel 0.6,0,0 --seconds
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
    - speed: 0.3871
      cot: 3.1246
      stride_frequency: 1.75
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.75 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.4558
      cot: 3.0618
      stride_frequency: 1.75
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.75 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.554
      cot: 2.6611
      stride_frequency: 1.75
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.75 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.6545
      cot: 2.6232
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.7507
      cot: 2.8743
      stride_frequency: 2.25
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2.25 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.8419
      cot: 2.6697
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
  trot:
    top_speed: 1.1364
    points:
    - speed: 0.101
      cot: 3.7859
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.2008
      cot: 2.8695
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.3071
      cot: 4.4181
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3809
      cot: 4.5623
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.5043
      cot: 3.8988
      stride_frequency: 1.75
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.75 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5581
      cot: 3.8895
      stride_frequency: 1.75
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.75 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.6839
      cot: 3.5535
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.7562
      cot: 3.2647
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.8387
      cot: 2.9764
      stride_frequency: 2.0
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
    - speed: 0.9207
      cot: 3.1022
      stride_frequency: 2.0
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 1,0,0 --seconds
        8 --feedback on
    - speed: 0.9955
      cot: 3.2459
      stride_frequency: 2.0
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 1.1,0,0 --seconds
        8 --feedback on
    - speed: 1.1014
      cot: 3.3902
      stride_frequency: 2.25
      command: 1.2
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2.25 --cmd-vel 1.2,0,0 --seconds
        8 --feedback on
    - speed: 1.1364
      cot: 3.6893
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
    - speed: 0.203
      cot: 4.0103
      stride_frequency: 2.25
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.25 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2728
      cot: 3.1381
      stride_frequency: 2.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3823
      cot: 3.3911
      stride_frequency: 2.25
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.25 --cmd-vel 0.4,0,0 --seconds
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
    - speed: 0.6477
      cot: 3.191
      stride_frequency: 2.25
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.25 --cmd-vel 0.7,0,0 --seconds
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
    top_speed: 0.8022
    points:
    - speed: 0.1035
      cot: 5.9484
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.2069
      cot: 4.0561
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.2873
      cot: 3.171
      stride_frequency: 1.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.4022
      cot: 4.8472
      stride_frequency: 1.75
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1.75 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.4522
      cot: 4.8524
      stride_frequency: 1.75
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1.75 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5467
      cot: 4.7586
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.68
      cot: 4.5881
      stride_frequency: 2.25
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.25 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
    - speed: 0.7318
      cot: 4.1397
      stride_frequency: 2.25
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.25 --cmd-vel 0.8,0,0 --seconds
        8 --feedback on
    - speed: 0.7446
      cot: 3.9918
      stride_frequency: 2.25
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.25 --cmd-vel 0.9,0,0 --seconds
        8 --feedback on
    - speed: 0.7761
      cot: 4.0511
      stride_frequency: 2.25
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.25 --cmd-vel 1,0,0 --seconds
        8 --feedback on
    - speed: 0.8022
      cot: 4.5001
      stride_frequency: 2.5
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.5 --cmd-vel 1.1,0,0 --seconds
        8 --feedback on
  transverse_gallop:
    top_speed: 0.6802
    points:
    - speed: 0.1033
      cot: 2.7845
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1 --cmd-vel 0.1,0,0
        --seconds 8 --feedback on
    - speed: 0.2007
      cot: 2.3061
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1 --cmd-vel 0.2,0,0
        --seconds 8 --feedback on
    - speed: 0.301
      cot: 2.6861
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1.5 --cmd-vel 0.3,0,0
        --seconds 8 --feedback on
    - speed: 0.3648
      cot: 2.8438
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1.5 --cmd-vel 0.4,0,0
        --seconds 8 --feedback on
    - speed: 0.4853
      cot: 3.3556
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2 --cmd-vel 0.5,0,0
        --seconds 8 --feedback on
    - speed: 0.5453
      cot: 2.9022
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2 --cmd-vel 0.6,0,0
        --seconds 8 --feedback on
    - speed: 0.6478
      cot: 3.4145
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2.5 --cmd-vel 0.7,0,0
        --seconds 8 --feedback on
    - speed: 0.6802
      cot: 3.091
      stride_frequency: 2.25
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2.25 --cmd-vel
        0.8,0,0 --seconds 8 --feedback on
  rotary_gallop:
    top_speed: 1.0088
    points:
    - speed: 0.1012
      cot: 2.3479
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1 --cmd-vel 0.1,0,0
        --seconds 8 --feedback on
    - speed: 0.2009
      cot: 2.0538
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1 --cmd-vel 0.2,0,0
        --seconds 8 --feedback on
    - speed: 0.301
      cot: 2.7189
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.3,0,0
        --seconds 8 --feedback on
    - speed: 0.3685
      cot: 2.8774
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.4,0,0
        --seconds 8 --feedback on
    - speed: 0.4502
      cot: 3.1671
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.5,0,0
        --seconds 8 --feedback on
    - speed: 0.5477
      cot: 2.9124
      stride_frequency: 1.75
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.75 --cmd-vel 0.6,0,0
        --seconds 8 --feedback on
    - speed: 0.6388
      cot: 2.7576
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.7,0,0
        --seconds 8 --feedback on
    - speed: 0.735
      cot: 2.9717
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.8,0,0
        --seconds 8 --feedback on
    - speed: 0.806
      cot: 2.8285
      stride_frequency: 2.25
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.25 --cmd-vel 0.9,0,0
        --seconds 8 --feedback on
    - speed: 0.8848
      cot: 2.6566
      stride_frequency: 2.5
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.5 --cmd-vel 1,0,0
        --seconds 8 --feedback on
    - speed: 0.9651
      cot: 2.8063
      stride_frequency: 2.5
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.5 --cmd-vel 1.1,0,0
        --seconds 8 --feedback on
    - speed: 1.0088
      cot: 2.8337
      stride_frequency: 2.25
      command: 1.2
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.25 --cmd-vel 1.2,0,0
        --seconds 8 --feedback on
  canter:
    top_speed: 0.6163
    points:
    - speed: 0.1012
      cot: 2.0787
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8 --feedback on
    - speed: 0.2001
      cot: 2.4623
      stride_frequency: 1.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.2,0,0 --seconds
        8 --feedback on
    - speed: 0.3006
      cot: 2.5268
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.3,0,0 --seconds
        8 --feedback on
    - speed: 0.3821
      cot: 2.7552
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.4,0,0 --seconds
        8 --feedback on
    - speed: 0.4608
      cot: 3.0507
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.5,0,0 --seconds
        8 --feedback on
    - speed: 0.5897
      cot: 3.5911
      stride_frequency: 2.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 2.5 --cmd-vel 0.6,0,0 --seconds
        8 --feedback on
    - speed: 0.6163
      cot: 3.7546
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 2.5 --cmd-vel 0.7,0,0 --seconds
        8 --feedback on
