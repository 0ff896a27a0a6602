# cpg_ros gait library: parameter sets of eq. (15), keyed by leg count, then gait name.
#
# Fields: pattern (the primary pattern the set produces, named as `cpg gaits` lists them),
# c, alpha, beta, gamma, delta (eq. 14-15); optional a, b (default 0.02 and 0.2, paper §6),
# extra_couplings (list of {offset, cross, x, y}: additional Γ-orbits of connections, §3),
# source and note (where the numbers come from).
# `stand` is built in. Leg counts other than 4 are written by `cpg design --write`.
legs:
  4:
    # Table 5 of Golubitsky, Stewart, Buono & Collins (1998), with a = 0.02, b = 0.2.
    pronk: {pattern: pronk, c: 0.5, alpha: 0.01, beta: 0.014, gamma: 0.025, delta: 0.02,
            source: 'Table 5'}
    pace: {pattern: pace, c: 0.44, alpha: 0.025, beta: 0.02, gamma: -0.01, delta: -0.012,
           source: 'Table 5'}
    bound: {pattern: bound, c: 0.44, alpha: -0.01, beta: -0.0102, gamma: 0.025, delta: 0.02,
            source: 'Table 5'}
    trot: {pattern: trot, c: 0.44, alpha: -0.02, beta: -0.002, gamma: -0.025, delta: 0.015,
           source: 'Table 5'}
    jump: {pattern: jump+, c: 0.44, alpha: -0.02, beta: 0.01, gamma: 0.025, delta: 0.015,
           source: 'Table 5'}
    walk: {pattern: walk+, c: 0.44, alpha: -0.01, beta: 0.0102, gamma: -0.025, delta: 0.02,
           source: 'Table 5'}
