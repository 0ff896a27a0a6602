# Mechanical cost of transport by gait and speed, measured in MuJoCo (cpg_ros.sim.cost_sweep):
# CoT = sum |tau q_dot| / (m g v) over whole strides (sim/metrics.py). Every point is the
# cheapest of the stride frequencies tried at that commanded speed, its `source` the run;
# top_speed is the gait's fastest point (beyond it every run fell or none gained speed).
# Read by cpg_ros.body.gait_choice (GaitChooser); written by `cpg sim --cost-table --write`.
robot: unitree_go2
source: cpg sim --cost-table --robot unitree_go2 --write
conditions:
  joint_damping:
  - 2.0
  gains: the profile's (kp, kd)
  seconds: 8.0
  frequencies:
  - 1.0
  - 1.5
  - 2.0
  - 2.5
  speed_step: 0.1
  physics: 2 ms
  compensation: on (the profile states its joint dynamics)
  feedback: none (open loop)
  measured: 2026-12-17 11:39-12:04 UTC, tree of 99eaada, AMD EPYC 2 cores (shared); speed and cot as
    printed by the sweep (3 decimals)
# The hysteresis: the Go2's curves lie within 10-20 % of each other over most speeds, so at
# the default margin 0.1 the chooser changes gait 4 times up and 3 down on a 0.1 -> 1.0 ->
# 0.1 m/s ramp; at 0.2, twice each way (`python bench/gait_speed.py --margins 1.0`).
margin: 0.2
gaits:
  pronk:
    top_speed: 0.569
    points:
    - speed: 0.048
      cot: 11.329
      stride_frequency: 2.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.1,0,0 --seconds
        8
    - speed: 0.11
      cot: 5.477
      stride_frequency: 1.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 1.5 --cmd-vel 0.2,0,0 --seconds
        8
    - speed: 0.197
      cot: 4.454
      stride_frequency: 2.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.3,0,0 --seconds
        8
    - speed: 0.274
      cot: 4.249
      stride_frequency: 2.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.4,0,0 --seconds
        8
    - speed: 0.348
      cot: 4.356
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8
    - speed: 0.378
      cot: 4.513
      stride_frequency: 2.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2.5 --cmd-vel 0.6,0,0 --seconds
        8
    - speed: 0.391
      cot: 4.819
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2.5 --cmd-vel 0.7,0,0 --seconds
        8
    - speed: 0.484
      cot: 4.624
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2.5 --cmd-vel 0.8,0,0 --seconds
        8
    - speed: 0.519
      cot: 4.474
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8
    - speed: 0.553
      cot: 4.398
      stride_frequency: 2.5
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2.5 --cmd-vel 1,0,0 --seconds
        8
    - speed: 0.569
      cot: 4.758
      stride_frequency: 2.5
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait pronk --stride-frequency 2.5 --cmd-vel 1.1,0,0 --seconds
        8
  pace:
    top_speed: 0.997
    points:
    - speed: 0.098
      cot: 6.753
      stride_frequency: 1.5
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 1.5 --cmd-vel 0.1,0,0 --seconds
        8
    - speed: 0.186
      cot: 3.929
      stride_frequency: 1.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 1.5 --cmd-vel 0.2,0,0 --seconds
        8
    - speed: 0.274
      cot: 3.111
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 1.5 --cmd-vel 0.3,0,0 --seconds
        8
    - speed: 0.36
      cot: 2.846
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 1.5 --cmd-vel 0.4,0,0 --seconds
        8
    - speed: 0.452
      cot: 2.762
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 1.5 --cmd-vel 0.5,0,0 --seconds
        8
    - speed: 0.547
      cot: 2.796
      stride_frequency: 1.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 1.5 --cmd-vel 0.6,0,0 --seconds
        8
    - speed: 0.641
      cot: 3.409
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8
    - speed: 0.728
      cot: 3.501
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.8,0,0 --seconds
        8
    - speed: 0.815
      cot: 3.609
      stride_frequency: 2.0
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 0.9,0,0 --seconds
        8
    - speed: 0.912
      cot: 3.265
      stride_frequency: 2.0
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 1,0,0 --seconds
        8
    - speed: 0.98
      cot: 3.446
      stride_frequency: 2.0
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 1.1,0,0 --seconds
        8
    - speed: 0.997
      cot: 3.47
      stride_frequency: 2.0
      command: 1.2
      source: cpg sim --robot unitree_go2 --gait pace --stride-frequency 2 --cmd-vel 1.2,0,0 --seconds
        8
  bound:
    top_speed: 0.76
    points:
    - speed: 0.089
      cot: 5.075
      stride_frequency: 1.5
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.5 --cmd-vel 0.1,0,0 --seconds
        8
    - speed: 0.173
      cot: 3.426
      stride_frequency: 1.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.5 --cmd-vel 0.2,0,0 --seconds
        8
    - speed: 0.256
      cot: 3.162
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.5 --cmd-vel 0.3,0,0 --seconds
        8
    - speed: 0.353
      cot: 3.216
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.5 --cmd-vel 0.4,0,0 --seconds
        8
    - speed: 0.465
      cot: 3.378
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.5 --cmd-vel 0.5,0,0 --seconds
        8
    - speed: 0.547
      cot: 3.093
      stride_frequency: 1.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 1.5 --cmd-vel 0.6,0,0 --seconds
        8
    - speed: 0.61
      cot: 3.045
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8
    - speed: 0.724
      cot: 3.164
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2.5 --cmd-vel 0.8,0,0 --seconds
        8
    - speed: 0.76
      cot: 3.08
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait bound --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8
  trot:
    top_speed: 1.187
    points:
    - speed: 0.1
      cot: 3.791
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8
    - speed: 0.187
      cot: 2.806
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.2,0,0 --seconds
        8
    - speed: 0.272
      cot: 2.843
      stride_frequency: 1.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.3,0,0 --seconds
        8
    - speed: 0.358
      cot: 3.148
      stride_frequency: 1.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1 --cmd-vel 0.4,0,0 --seconds
        8
    - speed: 0.436
      cot: 3.598
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.5,0,0 --seconds
        8
    - speed: 0.51
      cot: 3.325
      stride_frequency: 1.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.6,0,0 --seconds
        8
    - speed: 0.598
      cot: 3.532
      stride_frequency: 1.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.7,0,0 --seconds
        8
    - speed: 0.75
      cot: 3.232
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.8,0,0 --seconds
        8
    - speed: 0.835
      cot: 2.922
      stride_frequency: 2.0
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 0.9,0,0 --seconds
        8
    - speed: 0.919
      cot: 3.065
      stride_frequency: 2.0
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 1,0,0 --seconds
        8
    - speed: 0.997
      cot: 3.226
      stride_frequency: 2.0
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 1.1,0,0 --seconds
        8
    - speed: 1.011
      cot: 3.261
      stride_frequency: 2.0
      command: 1.2
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2 --cmd-vel 1.2,0,0 --seconds
        8
    - speed: 1.164
      cot: 3.678
      stride_frequency: 2.5
      command: 1.3
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2.5 --cmd-vel 1.3,0,0 --seconds
        8
    - speed: 1.187
      cot: 3.9
      stride_frequency: 2.5
      command: 1.4
      source: cpg sim --robot unitree_go2 --gait trot --stride-frequency 2.5 --cmd-vel 1.4,0,0 --seconds
        8
  jump:
    top_speed: 1.03
    points:
    - speed: 0.126
      cot: 3.288
      stride_frequency: 1.5
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 1.5 --cmd-vel 0.1,0,0 --seconds
        8
    - speed: 0.195
      cot: 2.99
      stride_frequency: 1.5
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 1.5 --cmd-vel 0.2,0,0 --seconds
        8
    - speed: 0.33
      cot: 2.993
      stride_frequency: 2.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.3,0,0 --seconds
        8
    - speed: 0.419
      cot: 3.134
      stride_frequency: 2.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.4,0,0 --seconds
        8
    - speed: 0.497
      cot: 3.412
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.5,0,0 --seconds
        8
    - speed: 0.583
      cot: 3.112
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.6,0,0 --seconds
        8
    - speed: 0.633
      cot: 3.067
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2 --cmd-vel 0.7,0,0 --seconds
        8
    - speed: 0.706
      cot: 3.303
      stride_frequency: 2.5
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.8,0,0 --seconds
        8
    - speed: 0.738
      cot: 3.237
      stride_frequency: 2.5
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 0.9,0,0 --seconds
        8
    - speed: 0.796
      cot: 3.468
      stride_frequency: 2.5
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 1,0,0 --seconds
        8
    - speed: 0.84
      cot: 3.334
      stride_frequency: 2.5
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 1.1,0,0 --seconds
        8
    - speed: 0.875
      cot: 3.286
      stride_frequency: 2.5
      command: 1.2
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 1.2,0,0 --seconds
        8
    - speed: 0.96
      cot: 3.408
      stride_frequency: 2.5
      command: 1.3
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 1.3,0,0 --seconds
        8
    - speed: 1.03
      cot: 3.552
      stride_frequency: 2.5
      command: 1.4
      source: cpg sim --robot unitree_go2 --gait jump --stride-frequency 2.5 --cmd-vel 1.4,0,0 --seconds
        8
  walk:
    top_speed: 0.915
    points:
    - speed: 0.095
      cot: 6.241
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8
    - speed: 0.187
      cot: 4.572
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.2,0,0 --seconds
        8
    - speed: 0.276
      cot: 3.537
      stride_frequency: 1.0
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.3,0,0 --seconds
        8
    - speed: 0.343
      cot: 3.744
      stride_frequency: 1.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1 --cmd-vel 0.4,0,0 --seconds
        8
    - speed: 0.424
      cot: 3.864
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1.5 --cmd-vel 0.5,0,0 --seconds
        8
    - speed: 0.48
      cot: 3.668
      stride_frequency: 1.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1.5 --cmd-vel 0.6,0,0 --seconds
        8
    - speed: 0.58
      cot: 3.732
      stride_frequency: 1.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 1.5 --cmd-vel 0.7,0,0 --seconds
        8
    - speed: 0.688
      cot: 3.707
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 0.8,0,0 --seconds
        8
    - speed: 0.717
      cot: 3.559
      stride_frequency: 2.0
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 0.9,0,0 --seconds
        8
    - speed: 0.766
      cot: 3.832
      stride_frequency: 2.0
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 1,0,0 --seconds
        8
    - speed: 0.86
      cot: 3.892
      stride_frequency: 2.0
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 1.1,0,0 --seconds
        8
    - speed: 0.876
      cot: 3.918
      stride_frequency: 2.0
      command: 1.2
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2 --cmd-vel 1.2,0,0 --seconds
        8
    - speed: 0.915
      cot: 4.847
      stride_frequency: 2.5
      command: 1.3
      source: cpg sim --robot unitree_go2 --gait walk --stride-frequency 2.5 --cmd-vel 1.3,0,0 --seconds
        8
  transverse_gallop:
    top_speed: 0.409
    points:
    - speed: 0.076
      cot: 2.77
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1 --cmd-vel 0.1,0,0
        --seconds 8
    - speed: 0.134
      cot: 2.771
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1 --cmd-vel 0.2,0,0
        --seconds 8
    - speed: 0.208
      cot: 3.526
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 1.5 --cmd-vel 0.3,0,0
        --seconds 8
    - speed: 0.328
      cot: 3.653
      stride_frequency: 2.0
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2 --cmd-vel 0.4,0,0
        --seconds 8
    - speed: 0.409
      cot: 3.796
      stride_frequency: 2.0
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait transverse_gallop --stride-frequency 2 --cmd-vel 0.5,0,0
        --seconds 8
  rotary_gallop:
    top_speed: 0.923
    points:
    - speed: 0.065
      cot: 3.243
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1 --cmd-vel 0.1,0,0
        --seconds 8
    - speed: 0.136
      cot: 2.543
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1 --cmd-vel 0.2,0,0
        --seconds 8
    - speed: 0.239
      cot: 2.953
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.3,0,0
        --seconds 8
    - speed: 0.33
      cot: 3.224
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.4,0,0
        --seconds 8
    - speed: 0.433
      cot: 3.446
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 1.5 --cmd-vel 0.5,0,0
        --seconds 8
    - speed: 0.528
      cot: 3.275
      stride_frequency: 2.0
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.6,0,0
        --seconds 8
    - speed: 0.597
      cot: 3.119
      stride_frequency: 2.0
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.7,0,0
        --seconds 8
    - speed: 0.695
      cot: 3.299
      stride_frequency: 2.0
      command: 0.8
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.8,0,0
        --seconds 8
    - speed: 0.765
      cot: 3.116
      stride_frequency: 2.0
      command: 0.9
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2 --cmd-vel 0.9,0,0
        --seconds 8
    - speed: 0.798
      cot: 3.002
      stride_frequency: 2.5
      command: 1.0
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.5 --cmd-vel 1,0,0
        --seconds 8
    - speed: 0.923
      cot: 3.019
      stride_frequency: 2.5
      command: 1.1
      source: cpg sim --robot unitree_go2 --gait rotary_gallop --stride-frequency 2.5 --cmd-vel 1.1,0,0
        --seconds 8
  canter:
    top_speed: 0.586
    points:
    - speed: 0.08
      cot: 2.241
      stride_frequency: 1.0
      command: 0.1
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1 --cmd-vel 0.1,0,0 --seconds
        8
    - speed: 0.159
      cot: 2.174
      stride_frequency: 1.0
      command: 0.2
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1 --cmd-vel 0.2,0,0 --seconds
        8
    - speed: 0.271
      cot: 2.628
      stride_frequency: 1.5
      command: 0.3
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.3,0,0 --seconds
        8
    - speed: 0.359
      cot: 2.959
      stride_frequency: 1.5
      command: 0.4
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.4,0,0 --seconds
        8
    - speed: 0.436
      cot: 3.407
      stride_frequency: 1.5
      command: 0.5
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 1.5 --cmd-vel 0.5,0,0 --seconds
        8
    - speed: 0.523
      cot: 3.583
      stride_frequency: 2.5
      command: 0.6
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 2.5 --cmd-vel 0.6,0,0 --seconds
        8
    - speed: 0.586
      cot: 3.794
      stride_frequency: 2.5
      command: 0.7
      source: cpg sim --robot unitree_go2 --gait canter --stride-frequency 2.5 --cmd-vel 0.7,0,0 --seconds
        8
