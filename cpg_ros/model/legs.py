"""The legs of a 2n-legged body in cell order, and their default names.

Cell 2k-1 drives the left leg of pair k and cell 2k the right one, pairs counted from the
rear (§4.2: cell 1 left rear, 2 right rear, 3 left front, 4 right front), so the legs are
listed left, right for pair 1, then pair 2, and so on to the front.
"""

# The leg counts the package runs (the command, the node, a generated body): even, 2 to 200;
# 200 legs is the largest count the benchmarks tried (BENCHMARKS.md, 2. Scaling)
MIN_LEGS, MAX_LEGS = 2, 200

QUADRUPED = ['left_hind', 'right_hind', 'left_fore', 'right_fore']
HEXAPOD = ['left_hind', 'right_hind', 'left_middle', 'right_middle', 'left_fore', 'right_fore']


def leg_names(legs):
    """Default names of ``legs`` legs in cell order: the quadruped's and the hexapod's by
    position, otherwise ``left_<k>``, ``right_<k>`` with k = 1 the rearmost pair."""
    if legs == 4:
        return list(QUADRUPED)
    if legs == 6:
        return list(HEXAPOD)
    return [f'{side}_{k}' for k in range(1, legs // 2 + 1) for side in ('left', 'right')]


def short_name(name):
    """A leg's label for tables and plots: left_hind -> LH, right_middle -> RM, left_3 ->
    L3; any other name as it is."""
    bits = name.split('_')
    if len(bits) == 2 and bits[0] in ('left', 'right'):
        return bits[0][0].upper() + (bits[1][0].upper() if not bits[1].isdigit() else bits[1])
    return name
