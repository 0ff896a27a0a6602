"""The parameters of ``cpg_node`` (README: the parameter table), as ``parameters.Spec``.

``robot`` and ``gaits_file`` come first: the profile decides the leg count, the leg names
and which parameters exist (with a robot: ``step_length``, ``swing_height``,
``body_height``, ``cmd_vel_timeout``; without: the hip and knee amplitude and offset), and
the library decides the gaits.
"""

from dataclasses import dataclass

from cpg_ros.body.robot_profile import ProfileError, load_profile
from cpg_ros.cycles.cycle_supply import gait_jobs
from cpg_ros.model.gaits import STAND, GaitFileError, load_library
from cpg_ros.rhythm.setpoints import FIELDS
from cpg_ros.model.legs import MAX_LEGS, MIN_LEGS, leg_names as default_leg_names
from cpg_ros.ros.controller_outputs import OUTPUTS, command_index
from cpg_ros.ros.parameters import ConfigError, Spec, declare
from cpg_ros.ros.robot_io import robot_specs
from cpg_ros.body.auto_gait import AUTO, AutoGait

DEFAULT_GAIT = {4: 'walk', 6: 'tripod'}
ANGLE = 3.14159

BASE = [
    Spec('robot', '', 'robot profile: a name of the package\'s config/robots/ (e.g. '
         'unitree_go2), a profile\'s path, a URDF file (.urdf), or robot_description (the '
         'URDF of the robot_description parameter, else of the latched robot_description '
         'topic); empty = the network\'s own signals (<leg>_hip, <leg>_knee)',
         read_only=True),
    Spec('robot_description', '', 'the robot\'s URDF (as robot_state_publisher takes it), '
         'for robot:=robot_description', read_only=True),
    Spec('robot_overlay', '', 'with a URDF: the overlay file of what a URDF cannot know '
         '(stance, shaping, gains: cpg profile --help); empty = stated defaults',
         read_only=True),
    Spec('robot_description_timeout', 10.0, 'longest wait, s, for the robot_description '
         'topic at start', 0.1, 600.0, read_only=True),
    Spec('gaits_file', '', 'gait library YAML; empty = the package\'s config/gaits.yaml',
         read_only=True),
]


def default_gait(library, legs):
    names = library.names(legs)
    preferred = DEFAULT_GAIT.get(legs)
    return preferred if preferred in names else names[0]


def legs_spec(default):
    def check(value):
        return '' if value % 2 == 0 else f'parameter legs={value} must be even'
    return Spec('legs', default, 'number of legs; the network has 2 x legs cells (with a '
                'robot: the profile\'s)', MIN_LEGS, MAX_LEGS, read_only=True, check=check,
                step=2)


def node_specs(legs, gait_names, default, profile=None, auto=False):
    """The parameters that depend on the leg count, the library and the robot; ``auto``:
    whether ``gait:=auto`` can choose for this robot."""
    choices = gait_names + [AUTO] if auto else gait_names

    def gait_check(value):
        if value == AUTO and not auto:
            return (f'gait {AUTO!r} needs a robot profile whose cost table or leg length '
                    'can choose among walk, trot and a gallop' + (
                        '' if profile is not None else ' (no robot parameter)'))
        if value not in choices:
            return (f'gait {value!r} is not available for {legs} legs '
                    f'(available: {", ".join(choices)})')
        return ''

    def names_check(names):
        if len(names) != legs:
            return f'parameter leg_names has {len(names)} names {list(names)!r}, legs={legs} ' \
                   f'needs {legs}'
        if len(set(names)) != legs or not all(names):
            return f'parameter leg_names={list(names)!r} must be {legs} distinct, non-empty ' \
                   'names'
        if profile is not None and list(names) != profile.body.leg_names():
            return (f'parameter leg_names={list(names)!r}: with robot {profile.name!r} the '
                    f'legs are the profile\'s, {profile.body.leg_names()!r}')
        return ''
    names = profile.body.leg_names() if profile is not None else default_leg_names(legs)
    specs = [
        Spec('gait', default, 'active gait; setting it switches like ~/set_gait/<gait>; '
             'auto (with a robot): chosen from the commanded speed',
             constraints='one of: ' + ', '.join(choices), check=gait_check),
        Spec('rate_hz', 200.0, 'publishing rate, Hz', 1.0, 2000.0),
        Spec('stride_frequency_hz', 1.0, 'strides per second, whatever the gait', 0.05, 10.0),
        Spec('leg_names', names, 'leg names in leg order (pairs from the rear, left then '
             'right)', read_only=True, check=names_check),
    ]
    if profile is not None:
        specs += robot_specs(profile)
    else:
        for field, value in zip(FIELDS, (0.3, 0.0, 0.3, 0.0)):
            lo = 0.0 if field.endswith('amplitude') else -ANGLE
            specs.append(Spec(field, value, f'{field.replace("_", " ")} of the setpoints, rad',
                              lo, ANGLE))
    specs += output_specs()
    specs += [
        Spec('per_leg_topics', True, 'also publish ~/legs/<leg> (one message per leg per '
             'tick)', read_only=True),
        Spec('autostart', True, 'configure and activate once spinning', read_only=True),
        Spec('design_timeout', 60.0, 'longest wait, s, for the limit cycle of the gait to '
             'start with (designing it, for a leg count without stored gaits); 0: only '
             'from the cache or computed in the node', 0.0, 3600.0, read_only=True),
    ]
    return specs


def output_specs():
    """The outputs for leg controllers (README: On a real robot)."""
    def outputs_check(value):
        bad = [v for v in value if v not in OUTPUTS]
        if bad or not value or len(set(value)) != len(value):
            return (f'parameter outputs={list(value)!r} must list some of '
                    f'{", ".join(OUTPUTS)}, each once')
        return ''
    return [
        Spec('outputs', ['joint_state'], 'what the node publishes the setpoints as: '
             'joint_state (~/joint_setpoints, ~/legs/<leg>), forward_command '
             '(Float64MultiArray for forward_command_controller), joint_trajectory '
             '(JointTrajectory for joint_trajectory_controller)', read_only=True,
             constraints='some of: ' + ', '.join(OUTPUTS), check=outputs_check),
        Spec('command_joints', [''], 'joint order of forward_command and joint_trajectory '
             '(the controller\'s joints parameter); [\'\'] = every joint in the node\'s '
             'order', read_only=True),
        Spec('forward_command_topic', 'forward_position_controller/commands',
             'topic of the forward_command output', read_only=True),
        Spec('trajectory_topic', 'joint_trajectory_controller/joint_trajectory',
             'topic of the joint_trajectory output', read_only=True),
        Spec('trajectory_rate_hz', 50.0, 'how often the joint_trajectory output is sent '
             '(and at once after a switch or a command)', 1.0, 500.0),
        Spec('trajectory_horizon_s', 0.1, 'how far ahead a trajectory reaches, s (points '
             'every 10 ms)', 0.01, 2.0),
    ]


@dataclass
class NodeConfig:
    """What a cpg_node is started with, checked: its robot (or None), leg count, gait
    library and the gaits' limit-cycle jobs, the parameter specs and their start values,
    the legs' joints and the controllers' joint order."""

    profile: object
    legs: int
    library: object
    jobs: list
    designed: bool
    gait_names: list
    default: str
    specs: list
    values: dict
    joints: list
    command: tuple
    auto: str = ''                # gait:=auto's gait at rest ('': auto cannot choose here)

    @property
    def start(self):
        """The gait whose limit cycle comes first."""
        gait = self.values['gait']
        if gait == AUTO:
            return self.auto
        return gait if gait != STAND else self.default


def configure(node):
    """Declare every parameter of ``node`` and check the values it starts with (the robot
    first: it decides the legs and which parameters exist); ``ConfigError`` naming the
    value otherwise."""
    base = declare(node, BASE)
    profile = None
    if base['robot'] == 'robot_description' or base['robot'].endswith('.urdf'):
        from cpg_ros.ros.robot_description import urdf_profile     # the URDF parser
        profile = urdf_profile(node, base)
    elif base['robot']:
        try:
            profile = load_profile(base['robot'])
        except ProfileError as exc:
            raise ConfigError(f'parameter robot={base["robot"]!r}: {exc}') from None
    legs_param = legs_spec(profile.body.n_legs if profile else 4)
    legs = declare(node, [legs_param])['legs']
    if profile and legs != profile.body.n_legs:
        raise ConfigError(f'parameter legs={legs}: robot {profile.name!r} has '
                          f'{profile.body.n_legs} legs')
    try:
        library = load_library(base['gaits_file'] or None)
    except GaitFileError as exc:
        raise ConfigError(str(exc)) from None
    jobs, designed = gait_jobs(library, legs)
    gait_names = [job.name for job in jobs] + [STAND]
    default = jobs[0].name if designed else default_gait(library, legs)
    chooser = AutoGait.for_profile(profile, gait_names) if profile is not None else None
    auto = chooser.chooser.preferred(0.0) if chooser is not None else ''
    specs = BASE + [legs_param] + node_specs(legs, gait_names, default, profile, bool(auto))
    values = dict(base, legs=legs, **declare(node, specs[len(BASE) + 1:]))
    joints = ([[j.name for j in leg.joints] for leg in profile.body.legs] if profile else
              [[f'{leg}_hip', f'{leg}_knee'] for leg in values['leg_names']])
    command, why = command_index([j for leg in joints for j in leg], values['command_joints'])
    if why:
        raise ConfigError(why)
    return NodeConfig(profile, legs, library, jobs, designed, gait_names, default, specs,
                      values, joints, command, auto)
