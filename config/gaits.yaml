# cpg_ros gait library: parameter sets of eq. (15), keyed by leg count, then gait name.
#
# Fields: pattern (the primary pattern the set produces, named as `cpg gaits` lists them),
# c, alpha, beta, gamma, delta (eq. 14-15); optional a, b (default 0.02 and 0.2, paper §6),
# extra_couplings (list of {offset, cross, x, y}: additional Γ-orbits of connections, §3),
# source and note (where the numbers come from: 'Table 5' for the six quadruped sets of
# Golubitsky, Stewart, Buono & Collins (1998), with a = 0.02 and b = 0.2; otherwise the
# `cpg design` command that found the set and what its verification measured).
# `stand` is built in. This file is written by `cpg design --write`, which keeps it in the
# form PyYAML emits (cpg_ros/analysis/design/library_file.py); edit it in that form.
legs:
  2:
    walk:
      pattern: walk
      c: 0.420546
      alpha: 0.029751
      beta: 0.025746
      gamma: -0.03
      delta: -0.02529
      source: cpg design --legs 2 --gait walk --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand walk grows at +0.02765, every other mode at most -0.02764;
        simulated 2167 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 6.943, x amplitude 0.724'
    hop:
      pattern: hop
      c: 0.476052
      alpha: 0.026747
      beta: 0.029181
      gamma: 0.025632
      delta: 0.03
      source: cpg design --legs 2 --gait hop --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4479..0.5474, |strengths| <= 0.03, Nelder-Mead
        from the 6 best, threshold 0.0; at the stand hop grows at +0.02782, every other mode at most
        -0.02782; simulated 2166 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 6.926, x amplitude 0.683'
  4:
    pronk:
      pattern: pronk
      c: 0.5
      alpha: 0.01
      beta: 0.014
      gamma: 0.025
      delta: 0.02
      source: Table 5
    pace:
      pattern: pace
      c: 0.44
      alpha: 0.025
      beta: 0.02
      gamma: -0.01
      delta: -0.012
      source: Table 5
    bound:
      pattern: bound
      c: 0.44
      alpha: -0.01
      beta: -0.0102
      gamma: 0.025
      delta: 0.02
      source: Table 5
    trot:
      pattern: trot
      c: 0.44
      alpha: -0.02
      beta: -0.002
      gamma: -0.025
      delta: 0.015
      source: Table 5
    jump:
      pattern: jump+
      c: 0.44
      alpha: -0.02
      beta: 0.01
      gamma: 0.025
      delta: 0.015
      source: Table 5
    walk:
      pattern: walk+
      c: 0.44
      alpha: -0.01
      beta: 0.0102
      gamma: -0.025
      delta: 0.02
      source: Table 5
    transverse_gallop:
      pattern: transverse_gallop
      phi: 0.1999
      c: 1.49555
      alpha: -0.04999
      beta: 0.018977
      gamma: 0.049834
      delta: 0.010156
      a: 0.713251
      b: 0.2
      extra_couplings:
      - offset: 1
        cross: true
        x: 0.037789
        y: 0.007858
      source: cpg design --legs 4 --gait transverse_gallop --seed 0
      note: 'cpg design (Table 4 secondary gait, parents bound and trot): 100 random balanced sets (seed
        0), |strengths| <= 0.05, extra orbits 1x, 76 kept its relations; Nelder-Mead (300 evaluations)
        from 1; cycle: period 8.552, phi 0.1999, largest Floquet multiplier 0.8025, Table 4 relations
        within 3.8e-08 cycle on all cells, A_2 0.9651, waveform difference 0.0567; simulated 3000 time
        units: seeded start reached it (error 0.0054 cycle), 5/5 perturbed starts'
    rotary_gallop:
      pattern: rotary_gallop
      phi: 0.801
      c: 0.941645
      alpha: 0.040583
      beta: -0.00393
      gamma: 0.049621
      delta: -0.003762
      a: 0.751758
      b: 0.2
      extra_couplings:
      - offset: 1
        cross: true
        x: -0.041742
        y: -0.046644
      source: cpg design --legs 4 --gait rotary_gallop --seed 0
      note: 'cpg design (Table 4 secondary gait, parents bound and pace): 100 random balanced sets (seed
        0), |strengths| <= 0.05, extra orbits 1x, 77 kept its relations; Nelder-Mead (300 evaluations)
        from 1; cycle: period 7.009, phi 0.8010, largest Floquet multiplier 0.8362, Table 4 relations
        within 5.0e-09 cycle on all cells, A_2 1.0216, waveform difference 0.0298; simulated 3000 time
        units: seeded start reached it (error 0.0016 cycle), 5/5 perturbed starts'
    canter:
      pattern: canter+
      phi: 0.263
      c: 1.499734
      alpha: -0.014651
      beta: 0.049974
      gamma: 0.043281
      delta: -0.014663
      a: 0.666224
      b: 0.2
      extra_couplings:
      - offset: 2
        cross: true
        x: 0.029729
        y: -0.003989
      source: cpg design --legs 4 --gait canter --seed 0
      note: 'cpg design (Table 4 secondary gait, parents jump+ and walk+): 100 random balanced sets (seed
        0), |strengths| <= 0.05, extra orbits 2x, 91 kept its relations; Nelder-Mead (300 evaluations)
        from 1; cycle: period 8.653, phi 0.2630, largest Floquet multiplier 0.8254, Table 4 relations
        within 5.8e-08 cycle on all cells, A_2 0.9854, waveform difference 0.0169; simulated 3000 time
        units: seeded start reached it (error 0.0005 cycle), 5/5 perturbed starts'
  6:
    tripod:
      pattern: tripod
      c: 0.4
      alpha: -0.022278
      beta: -0.022278
      gamma: 0.010383
      delta: -0.021522
      source: cpg design --legs 6 --gait tripod --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand tripod grows at +0.00557, every other mode at most -0.00557;
        simulated 2827 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 6.897, x amplitude 0.334'
    pronk:
      pattern: pronk
      c: 0.454921
      alpha: 0.03
      beta: 0.03
      gamma: -0.00707
      delta: 0.024031
      source: cpg design --legs 6 --gait pronk --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4479..0.5474, |strengths| <= 0.03, Nelder-Mead
        from the 6 best, threshold 0.0; at the stand pronk grows at +0.00750, every other mode at most
        -0.00750; simulated 2614 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 6.996, x amplitude 0.363'
    pace:
      pattern: pace
      c: 0.411161
      alpha: 0.03
      beta: 0.03
      gamma: -0.027526
      delta: -0.017736
      source: cpg design --legs 6 --gait pace --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand pace grows at +0.00750, every other mode at most -0.00750;
        simulated 2614 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.040, x amplitude 0.382'
    lurch:
      pattern: lurch
      c: 0.4
      alpha: -0.028643
      beta: -0.028643
      gamma: 0.004672
      delta: 0.021767
      source: cpg design --legs 6 --gait lurch --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand lurch grows at +0.00716, every other mode at most -0.00716;
        simulated 2643 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.007, x amplitude 0.378'
    inchworm:
      pattern: inchworm+
      c: 0.444083
      alpha: -0.01556
      beta: 0.029995
      gamma: 0.000147
      delta: 0.008698
      source: cpg design --legs 6 --gait inchworm --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand inchworm+ grows at +0.00328, every other mode at most
        -0.00328; simulated 3402 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 7.105, x amplitude 0.240'
    metachronal:
      pattern: metachronal+
      c: 0.420517
      alpha: -0.015284
      beta: 0.03
      gamma: -0.016567
      delta: -0.007822
      source: cpg design --legs 6 --gait metachronal --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand metachronal+ grows at +0.00342, every other mode at most
        -0.00329; simulated 3348 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 7.145, x amplitude 0.251'
    caterpillar:
      pattern: caterpillar+
      c: 0.430125
      alpha: -0.03
      beta: 0.016219
      gamma: 0.013881
      delta: 0.005218
      source: cpg design --legs 6 --gait caterpillar --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand caterpillar+ grows at +0.00378, every other mode at most
        -0.00378; simulated 3218 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 7.105, x amplitude 0.261'
    rolling_tripod:
      pattern: rolling_tripod+
      c: 0.416146
      alpha: -0.03
      beta: 0.015557
      gamma: -0.017879
      delta: 0.003916
      source: cpg design --legs 6 --gait rolling_tripod --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand rolling_tripod+ grows at +0.00395, every other mode at
        most -0.00395; simulated 3165 time units: seeded start reached it (error 0.0000 cycle on all
        cells), 5/5 random starts; period 7.203, x amplitude 0.271'
  8:
    wave_1:
      pattern: u1_1+
      c: 0.439381
      alpha: -0.008347
      beta: 0.03
      gamma: -0.017705
      delta: 0.007771
      source: cpg design --legs 8 --gait wave_1 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u1_1+ grows at +0.00610, every other mode at most +0.00189;
        simulated 2754 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.190, x amplitude 0.330'
    wave_2:
      pattern: u2_1+
      c: 0.429405
      alpha: -0.028055
      beta: 0.03
      gamma: -0.027864
      delta: 0.023995
      source: cpg design --legs 8 --gait wave_2 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand u2_1+ grows at +0.00263, every other mode at most -0.00263;
        simulated 3749 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.389, x amplitude 0.216'
    wave_3:
      pattern: u3_1+
      c: 0.411123
      alpha: -0.03
      beta: 0.007411
      gamma: -0.02551
      delta: 0.012654
      source: cpg design --legs 8 --gait wave_3 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand u3_1+ grows at +0.00236, every other mode at most -0.00236;
        simulated 3953 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.269, x amplitude 0.212'
    pronk:
      pattern: u0_0
      c: 0.451771
      alpha: 0.03
      beta: 0.03
      gamma: 0.021472
      delta: 6.4e-05
      source: cpg design --legs 8 --gait pronk --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4479..0.5474, |strengths| <= 0.03, Nelder-Mead
        from the 6 best, threshold 0.0; at the stand u0_0 grows at +0.00439, every other mode at most
        -0.00439; simulated 3048 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 7.007, x amplitude 0.279'
    pace:
      pattern: u0_1
      c: 0.415092
      alpha: 0.03
      beta: 0.03
      gamma: -0.02099
      delta: -0.016897
      source: cpg design --legs 8 --gait pace --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand u0_1 grows at +0.00439, every other mode at most -0.00439;
        simulated 3048 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.028, x amplitude 0.291'
  10:
    wave_1:
      pattern: u1_1+
      c: 0.438775
      alpha: -0.00406
      beta: 0.03
      gamma: -0.018252
      delta: 0.007063
      source: cpg design --legs 10 --gait wave_1 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u1_1+ grows at +0.00547, every other mode at most +0.00253;
        simulated 2842 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.181, x amplitude 0.313'
    wave_2:
      pattern: u2_1+
      c: 0.405742
      alpha: -0.019604
      beta: 0.029999
      gamma: -0.02923
      delta: -0.010327
      source: cpg design --legs 10 --gait wave_2 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u2_1+ grows at +0.00533, every other mode at most +0.00267;
        simulated 2864 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.200, x amplitude 0.319'
    wave_3:
      pattern: u3_1+
      c: 0.431061
      alpha: -0.029985
      beta: 0.021516
      gamma: -0.019551
      delta: 0.017726
      source: cpg design --legs 10 --gait wave_3 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u3_1+ grows at +0.00561, every other mode at most +0.00239;
        simulated 2820 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.281, x amplitude 0.317'
    wave_4:
      pattern: u4_1+
      c: 0.422013
      alpha: -0.029982
      beta: 0.005025
      gamma: 0.003572
      delta: -0.007162
      source: cpg design --legs 10 --gait wave_4 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u4_1+ grows at +0.00554, every other mode at most +0.00246;
        simulated 2832 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.031, x amplitude 0.322'
    pronk:
      pattern: u0_0
      c: 0.450229
      alpha: 0.03
      beta: 0.03
      gamma: 0.013105
      delta: 0.020433
      source: cpg design --legs 10 --gait pronk --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4479..0.5474, |strengths| <= 0.03, Nelder-Mead
        from the 6 best, threshold 0.0; at the stand u0_0 grows at +0.00286, every other mode at most
        -0.00286; simulated 3608 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 7.013, x amplitude 0.226'
    pace:
      pattern: u0_1
      c: 0.421681
      alpha: 0.03
      beta: 0.03
      gamma: -0.028884
      delta: -0.000419
      source: cpg design --legs 10 --gait pace --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand u0_1 grows at +0.00287, every other mode at most -0.00286;
        simulated 3607 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.133, x amplitude 0.233'
  12:
    wave_1:
      pattern: u1_1+
      c: 0.41763
      alpha: -0.001442
      beta: 0.02988
      gamma: -0.02103
      delta: -0.012664
      source: cpg design --legs 12 --gait wave_1 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u1_1+ grows at +0.00507, every other mode at most +0.00293;
        simulated 2909 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.107, x amplitude 0.310'
    wave_2:
      pattern: u2_1+
      c: 0.436085
      alpha: -0.014708
      beta: 0.03
      gamma: -0.015637
      delta: 0.006094
      source: cpg design --legs 12 --gait wave_2 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u2_1+ grows at +0.00491, every other mode at most +0.00309;
        simulated 2939 time units: seeded start reached it (error 0.0000 cycle on all cells), 4/5 random
        starts; period 7.194, x amplitude 0.296'
    wave_3:
      pattern: u3_1+
      c: 0.409855
      alpha: -0.028573
      beta: 0.03
      gamma: -0.028285
      delta: 0.000555
      source: cpg design --legs 12 --gait wave_3 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u3_1+ grows at +0.00504, every other mode at most +0.00296;
        simulated 2914 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.266, x amplitude 0.307'
    wave_4:
      pattern: u4_1+
      c: 0.414409
      alpha: -0.029983
      beta: 0.015713
      gamma: -0.021198
      delta: 0.004254
      source: cpg design --legs 12 --gait wave_4 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u4_1+ grows at +0.00508, every other mode at most +0.00292;
        simulated 2906 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.217, x amplitude 0.308'
    wave_5:
      pattern: u5_1+
      c: 0.417556
      alpha: -0.024881
      beta: 0.001884
      gamma: 0.006421
      delta: -0.017353
      source: cpg design --legs 12 --gait wave_5 --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u5_1+ grows at +0.00491, every other mode at most +0.00309;
        simulated 2937 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 6.969, x amplitude 0.305'
    pronk:
      pattern: u0_0
      c: 0.449369
      alpha: 0.03
      beta: 0.03
      gamma: 0.007753
      delta: 0.018409
      source: cpg design --legs 12 --gait pronk --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4479..0.5474, |strengths| <= 0.03, Nelder-Mead
        from the 6 best, threshold 0.0; at the stand u0_0 grows at +0.00201, every other mode at most
        -0.00201; simulated 4291 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 7.016, x amplitude 0.189'
    pace:
      pattern: u0_1
      c: 0.433208
      alpha: 0.029999
      beta: 0.029999
      gamma: 0.003209
      delta: -0.019586
      source: cpg design --legs 12 --gait pace --seed 0
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand u0_1 grows at +0.00201, every other mode at most -0.00201;
        simulated 4292 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 6.932, x amplitude 0.193'
  20:
    wave_1:
      pattern: u1_1+
      c: 0.416178
      alpha: 0.034184
      beta: 0.091581
      gamma: -0.08056
      delta: 0.045823
      source: cpg design --legs 20 --gait wave_1 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u1_1+ grows at +0.00559, every other mode at most +0.00241;
        simulated 2825 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.835, x amplitude 0.325'
    wave_2:
      pattern: u2_1+
      c: 0.430938
      alpha: -0.004841
      beta: 0.095185
      gamma: -0.041499
      delta: 0.029195
      source: cpg design --legs 20 --gait wave_2 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u2_1+ grows at +0.00520, every other mode at most +0.00280;
        simulated 2885 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.601, x amplitude 0.304'
    wave_3:
      pattern: u3_1+
      c: 0.421727
      alpha: -0.03669
      beta: 0.099914
      gamma: -0.004486
      delta: -0.010524
      source: cpg design --legs 20 --gait wave_3 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u3_1+ grows at +0.00494, every other mode at most +0.00306;
        simulated 2933 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.291, x amplitude 0.295'
    wave_4:
      pattern: u4_1+
      c: 0.412585
      alpha: -0.050218
      beta: 0.098545
      gamma: -0.029885
      delta: 0.017986
      source: cpg design --legs 20 --gait wave_4 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u4_1+ grows at +0.00508, every other mode at most +0.00292;
        simulated 2907 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.655, x amplitude 0.297'
    wave_5:
      pattern: u5_1+
      c: 0.4099
      alpha: -0.067943
      beta: 0.097109
      gamma: -0.056433
      delta: 0.068082
      source: cpg design --legs 20 --gait wave_5 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u5_1+ grows at +0.00559, every other mode at most +0.00241;
        simulated 2824 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 8.355, x amplitude 0.303'
    wave_6:
      pattern: u6_1+
      c: 0.400012
      alpha: -0.075059
      beta: 0.062481
      gamma: 0.013393
      delta: -0.022339
      source: cpg design --legs 20 --gait wave_6 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u6_1+ grows at +0.00510, every other mode at most +0.00290;
        simulated 2902 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 7.176, x amplitude 0.305'
    wave_7:
      pattern: u7_1+
      c: 0.400027
      alpha: -0.060942
      beta: 0.018117
      gamma: -0.065882
      delta: 0.072124
      source: cpg design --legs 20 --gait wave_7 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u7_1+ grows at +0.00502, every other mode at most +0.00298;
        simulated 2917 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 8.037, x amplitude 0.306'
    wave_8:
      pattern: u8_1+
      c: 0.406574
      alpha: -0.045539
      beta: 0.003641
      gamma: -0.022173
      delta: 0.021812
      source: cpg design --legs 20 --gait wave_8 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u8_1+ grows at +0.00467, every other mode at most +0.00332;
        simulated 2985 time units: seeded start reached it (error 0.0001 cycle on all cells), 2/5 random
        starts; period 7.318, x amplitude 0.300'
    wave_9:
      pattern: u9_1+
      c: 0.4
      alpha: -0.043978
      beta: -0.006368
      gamma: -0.000711
      delta: -0.001423
      source: cpg design --legs 20 --gait wave_9 --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.004; at the stand u9_1+ grows at +0.00435, every other mode at most +0.00365;
        simulated 3058 time units: seeded start reached it (error 0.0002 cycle on all cells), 3/5 random
        starts; period 7.106, x amplitude 0.294'
    pronk:
      pattern: u0_0
      c: 0.449809
      alpha: 0.1
      beta: 0.1
      gamma: -0.020133
      delta: 0.09092
      source: cpg design --legs 20 --gait pronk --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4479..0.5474, |strengths| <= 0.1, Nelder-Mead
        from the 6 best, threshold 0.0; at the stand u0_0 grows at +0.00245, every other mode at most
        -0.00245; simulated 3882 time units: seeded start reached it (error 0.0000 cycle on all cells),
        5/5 random starts; period 7.015, x amplitude 0.209'
    pace:
      pattern: u0_1
      c: 0.410146
      alpha: 0.099994
      beta: 0.099994
      gamma: -0.010526
      delta: -0.030792
      source: cpg design --legs 20 --gait pace --seed 0 --bound 0.1
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.1, Nelder-Mead from
        the 6 best, threshold 0.0; at the stand u0_1 grows at +0.00245, every other mode at most -0.00245;
        simulated 3882 time units: seeded start reached it (error 0.0000 cycle on all cells), 5/5 random
        starts; period 6.945, x amplitude 0.218'
  40:
    wave_2:
      pattern: u2_1+
      c: 0.441957
      alpha: 0.007382
      beta: 0.029995
      gamma: -0.016436
      delta: 0.006096
      extra_couplings:
      - offset: 20
        cross: false
        x: 0.007567
        y: 0.019064
      - offset: 10
        cross: true
        x: 0.027379
        y: -0.026187
      - offset: 30
        cross: true
        x: 0.029978
        y: -0.00636
      source: cpg design --legs 40 --gait wave_2 --seed 0 --extra resonant
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, extra orbits
        20 10x 30x, Nelder-Mead from the 6 best, threshold 0.004; at the stand u2_1+ grows at +0.00586,
        every other mode at most +0.00214; simulated 2786 time units: seeded start reached it (error
        0.0000 cycle on all cells), 5/5 random starts; period 7.141, x amplitude 0.325'
    wave_3:
      pattern: u3_1+
      c: 0.422122
      alpha: 0.018293
      beta: 0.027585
      gamma: -0.01466
      delta: 0.001723
      extra_couplings:
      - offset: 20
        cross: true
        x: 0.018388
        y: 0.001518
      - offset: 2
        cross: false
        x: -0.006489
        y: 0.016573
      - offset: 3
        cross: false
        x: -0.028161
        y: 0.03
      source: cpg design --legs 40 --gait wave_3 --seed 0 --extra resonant,2,3
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, extra orbits
        20x 2 3, Nelder-Mead from the 6 best, threshold 0.0; at the stand u3_1+ grows at +0.00440, every
        other mode at most -0.00440; simulated 3047 time units: seeded start reached it (error 0.0000
        cycle on all cells), 5/5 random starts; period 7.326, x amplitude 0.280'
    wave_4:
      pattern: u4_1+
      c: 0.412461
      alpha: -0.005065
      beta: 0.03
      gamma: -0.020649
      delta: -0.017927
      extra_couplings:
      - offset: 10
        cross: false
        x: 0.016725
        y: 0.012355
      - offset: 20
        cross: false
        x: -0.022466
        y: 0.014567
      - offset: 30
        cross: false
        x: 0.024289
        y: 0.001647
      - offset: 5
        cross: true
        x: 0.008481
        y: 0.029442
      - offset: 15
        cross: true
        x: -0.008095
        y: 0.03
      - offset: 25
        cross: true
        x: -0.03
        y: 0.011231
      - offset: 35
        cross: true
        x: 0.02392
        y: 0.007407
      source: cpg design --legs 40 --gait wave_4 --seed 0 --extra resonant
      note: 'cpg design: 20000 random sets (seed 0) in c 0.4..0.5, |strengths| <= 0.03, extra orbits
        10 20 30 5x 15x 25x 35x, Nelder-Mead from the 6 best, threshold 0.0; at the stand u4_1+ grows
        at +0.00511, every other mode at most -0.00511; simulated 2901 time units: seeded start reached
        it (error 0.0000 cycle on all cells), 5/5 random starts; period 7.092, x amplitude 0.313'
