"""The ``<node>: pattern generator`` diagnostic status of ``cpg_node``."""

import time

from diagnostic_msgs.msg import DiagnosticStatus, KeyValue

ERROR_SHOWN_S = 10.0     # a divergence is an ERROR status for this long


def generator_status(node):
    """The status of ``node`` (a ``CpgNode``) over the window since the last call."""
    now = time.monotonic()
    ticks, late, seconds = node.counters.window(now)
    rate = ticks / seconds if seconds else 0.0
    gen, gaits = node.generator, node.gaits
    nominal = float(node.get_parameter('rate_hz').value)
    values = {
        'gait': gaits.running or gaits.target,
        'active': str(node.active).lower(),
        'legs': str(node.legs),
        'rate_hz': f'{nominal:g}',
        'achieved_rate_hz': f'{rate:.1f}',
        'late_ticks': str(late),
        'late_ticks_total': str(node.counters.late_total),
        'transition_in_progress': str(bool(gen and gen.switching)).lower(),
        'stride_frequency_hz': f'{node.stride_frequency():g}',
        'divergence_resets': str(gen.resets if gen else 0),
        'clock_resets': str(node.counters.clock_resets),
        'skipped_periods': str(gen.skipped_periods if gen else 0),
        'unavailable_gaits': ', '.join(sorted(gaits.unavailable)) or 'none',
        'waiting_for_gait': gaits.pending or 'none',
        'limit_cycles_ready': f'{len(gaits.supply.ready)} of {len(gaits.supply.jobs)}',
    }
    if node.profile is not None:
        values['robot'] = node.profile.name
        values['limited_ticks_total'] = str(node.counters.limited)
        values.update(node.commands.status())
        if node.joint_states is not None:
            values.update(node.joint_states.status())
        if node.body_inputs is not None:
            values.update(node.body_inputs.status())
        if node.auto is not None and node.auto.on:
            values['gait_choice'] = f'auto: {node.auto.why()}'
            usable = node.auto.usable()
            if usable:
                values['gait_usable'] = usable
    status = DiagnosticStatus(name=f'{node.get_name()}: pattern generator',
                              hardware_id=node.get_fully_qualified_name(),
                              values=[KeyValue(key=k, value=v) for k, v in values.items()])
    if gaits.diverged_at is not None and now - gaits.diverged_at < ERROR_SHOWN_S:
        status.level = DiagnosticStatus.ERROR
        status.message = 'network state diverged; reset to the stand'
    elif not node.active:
        status.level, status.message = DiagnosticStatus.OK, 'inactive'
    elif seconds and rate < 0.9 * nominal:
        status.level = DiagnosticStatus.WARN
        status.message = f'publishing at {rate:.1f} Hz of {nominal:g} Hz'
    elif late:
        status.level, status.message = DiagnosticStatus.WARN, f'{late} late ticks'
    else:
        status.level, status.message = DiagnosticStatus.OK, 'running'
    return status
