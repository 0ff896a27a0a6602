"""``cpg record``: the running nodes' topics into a rosbag2 bag (MCAP), as ``ros2 bag record``
writes one, through ``rosbags`` (no ``ros2 bag`` needed).

* Topics: every 0.5 s the graph's topics (names and types, as the middleware reports them)
  are matched against the patterns: by default ``DEFAULT_TOPICS`` (a name pattern and the
  type it must have), or the names and shell-style patterns given (any type). A topic is
  taken once it has a publisher, so topics that appear later (a node started after the
  recorder, ``cpg_sim``) are recorded from then on.
* Subscriptions are raw: the serialized messages go into the bag as they came, undecoded.
  QoS follows the publishers: reliable if they all are, else best effort; transient local
  if they all are (so a latched ``~/gait`` sent before the recorder started is recorded).
* Message definitions: rosbags' Jazzy types, if their hash equals the publisher's type
  hash; else the ``.msg`` files of the installed packages (ament index), if theirs does;
  else the topic is not recorded (one warning). Foxglove and ``ros2 bag`` read the
  definitions from the bag.
* Timestamps: receive time on the recorder's clock (ROS time), as ``ros2 bag record``.
* The bag (rosbag2 version 9, Jazzy's: ``metadata.yaml`` and ``<name>.mcap``) is created at
  the first topic, never over an existing path, and closed on ``--duration``, SIGINT or
  SIGTERM; a recording killed otherwise is truncated.
"""

import fnmatch
import importlib
import itertools
import os
import sys
import time
from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from cpg_ros.analysis.bags import rosbags_modules
from cpg_ros.errors import CpgError

# what the running nodes publish (cpg_node, cpg_monitor, and cpg_sim when it runs), by name
# pattern and type; '*' also matches '/', so any namespace
DEFAULT_TOPICS = (
    ('*/joint_setpoints', 'sensor_msgs/msg/JointState'),   # cpg_node's setpoints
    ('*/leg_phases', 'std_msgs/msg/Float64MultiArray'),    # cpg_node (robot profiles)
    ('*/gait', 'std_msgs/msg/String'),                     # cpg_node's and cpg_monitor's
    ('*/phases', 'std_msgs/msg/Float64MultiArray'),        # cpg_monitor
    ('*/frequency', 'std_msgs/msg/Float64'),               # cpg_monitor
    ('/diagnostics', 'diagnostic_msgs/msg/DiagnosticArray'),
    ('*/joint_states', 'sensor_msgs/msg/JointState'),      # cpg_sim (and any robot)
    ('*/odom', 'nav_msgs/msg/Odometry'),                   # cpg_sim
    ('*/contacts', 'std_msgs/msg/Float64MultiArray'),      # cpg_sim
)
DISCOVERY_S = 0.5
STORAGE_VERSION = 9       # rosbag2 metadata version of Jazzy
_ids = itertools.count()


class RecordError(CpgError):
    """Becomes a one-line error of ``cpg record``."""


def wanted(name, msgtype, patterns):
    """Does topic ``name`` of type ``msgtype`` match one of ``patterns`` ((pattern, type or
    None))?"""
    return any(fnmatch.fnmatchcase(name, pat) and (typ is None or typ == msgtype)
               for pat, typ in patterns)


def message_class(msgtype):
    """The Python class of ``pkg/msg/Type`` (``None`` if it is not installed)."""
    pkg, kind, name = (msgtype.split('/') + ['', ''])[:3]
    try:
        return getattr(importlib.import_module(f'{pkg}.{kind}'), name)
    except (ImportError, AttributeError, ValueError):
        return None


class Definitions:
    """Message definitions (text and RIHS01 hash) for the bag's connections."""

    def __init__(self):
        _, self.typesys = rosbags_modules()
        self.store = self.typesys.get_typestore(self.typesys.Stores.ROS2_JAZZY)
        self.installed = None     # a typestore of the installed .msg files, made on demand

    def lookup(self, msgtype, graph_hash=''):
        """(msgdef, rihs01) for ``msgtype`` whose hash is ``graph_hash`` (any if empty), or
        ``None``."""
        for store in (self.store, self._installed_store(msgtype)):
            if store is None:
                continue
            try:
                rihs = store.hash_rihs01(msgtype)
                msgdef, _ = store.generate_msgdef(msgtype, ros_version=2)
            except (KeyError, self.typesys.TypesysError):
                continue
            if not graph_hash or rihs == graph_hash:
                return msgdef, rihs
        return None

    def _installed_store(self, msgtype):
        if self.installed is None:
            self.installed = self.typesys.get_typestore(self.typesys.Stores.EMPTY)
        try:
            self._register(msgtype, set())
        except (OSError, LookupError, ValueError, self.typesys.TypesysError):
            return None
        return self.installed

    def _register(self, msgtype, seen):
        """Register ``msgtype`` and what it refers to from the installed ``.msg`` files."""
        if msgtype in self.installed.fielddefs or msgtype in seen:
            return
        seen.add(msgtype)
        pkg, kind, name = msgtype.split('/')
        text = _msg_file(pkg, kind, name).read_text(encoding='utf-8')
        typs = self.typesys.get_types_from_msg(text, msgtype)
        for _, fields in typs.values():
            for _, desc in fields:
                for ref in _references(desc):
                    self._register(ref, seen)
        self.installed.register(typs)


def _msg_file(pkg, kind, name):
    """``<share>/<pkg>/<kind>/<name>.msg`` of the installed package: from the ament index, else
    beside this Python (a venv of ROS wheels, where AMENT_PREFIX_PATH may be unset)."""
    from ament_index_python.packages import get_package_share_directory
    try:
        share = Path(get_package_share_directory(pkg))
    except (OSError, LookupError, ValueError):
        share = Path(sys.prefix) / 'share' / pkg
    return share / kind / f'{name}.msg'


def _references(desc):
    """Type names a field description (rosbags' (Nodetype, detail)) refers to."""
    nodetype, detail = desc
    if int(nodetype) == 2:                 # NAME
        return [detail]
    if int(nodetype) in (3, 4):            # ARRAY, SEQUENCE: (element, length)
        return _references(detail[0])
    return []


def _qos_of(infos):
    """The subscription's QoS for publishers ``infos``, and their profiles for the bag."""
    profiles = [i.qos_profile for i in infos]
    reliable = all(p.reliability == ReliabilityPolicy.RELIABLE for p in profiles)
    latched = all(p.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in profiles)
    qos = QoSProfile(depth=1000, history=HistoryPolicy.KEEP_LAST,
                     reliability=(ReliabilityPolicy.RELIABLE if reliable
                                  else ReliabilityPolicy.BEST_EFFORT),
                     durability=(DurabilityPolicy.TRANSIENT_LOCAL if latched
                                 else DurabilityPolicy.VOLATILE))
    return qos, profiles


def _bag_qos(profiles):
    """rclpy QoS profiles as rosbags ``Qos`` (the bag's ``offered_qos_profiles``)."""
    from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness,
                                    QosReliability, QosTime)

    def when(d):
        return QosTime(*divmod(int(d.nanoseconds), 1_000_000_000))
    return [Qos(QosHistory(int(p.history)), int(p.depth), QosReliability(int(p.reliability)),
                QosDurability(int(p.durability)), when(p.deadline), when(p.lifespan),
                QosLiveliness(int(p.liveliness)), when(p.liveliness_lease_duration),
                bool(p.avoid_ros_namespace_conventions)) for p in profiles]


class Recorder:
    """Records into a new bag at ``out`` the topics matching ``topics`` (names or patterns;
    default ``DEFAULT_TOPICS``). ``log``/``warn``: where progress and warnings go (lines).
    Needs an initialised rclpy context, or makes one."""

    def __init__(self, out, topics=None, log=None, warn=None):
        self.out = Path(out)
        if os.path.lexists(self.out):
            raise RecordError(f'{self.out} exists: not writing over it')
        self.patterns = [(p if p.startswith(('/', '*', '?', '[')) else '/' + p, None)
                         for p in topics] if topics else list(DEFAULT_TOPICS)
        self.log = log or (lambda line: print(line, flush=True))
        self.warn = warn or (lambda line: print(f'cpg record: warning: {line}',
                                                file=sys.stderr, flush=True))
        self.definitions = Definitions()
        from rosbags.rosbag2 import StoragePlugin, Writer, WriterError
        self._writer_types = (Writer, StoragePlugin, WriterError)
        self.writer = None
        self.counts = {}          # topic -> messages written
        self.types = {}           # topic -> type
        self._conns = {}
        self._subs = []
        self._refused = set()
        self.own_context = not rclpy.ok()
        if self.own_context:
            rclpy.init(args=['--ros-args', '--disable-rosout-logs'])
        self.node = rclpy.create_node(f'cpg_record_{os.getpid()}_{next(_ids)}')
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        self.started = None
        self.first_ns = self.last_ns = None

    # ------------------------------------------------------------------ topics
    def discover(self):
        """Subscribe to the new matching topics that have publishers; their names."""
        new = []
        for name, types in self.node.get_topic_names_and_types():
            if name in self.counts or name in self._refused:
                continue
            matching = [t for t in types if wanted(name, t, self.patterns)]
            if not matching:
                continue
            if len(types) > 1:
                self._refuse(name, f'it has {len(types)} types ({", ".join(types)})')
                continue
            infos = self.node.get_publishers_info_by_topic(name)
            if not infos:
                continue          # subscribers only, so far
            if self._subscribe(name, types[0], infos):
                new.append(name)
        return new

    def _refuse(self, name, why):
        self._refused.add(name)
        self.warn(f'not recording {name}: {why}')

    def _subscribe(self, name, msgtype, infos):
        cls = message_class(msgtype)
        if cls is None:
            self._refuse(name, f'{msgtype} is not installed here')
            return False
        hashes = {str(i.topic_type_hash) for i in infos} - {'', 'None'}
        graph_hash = hashes.pop() if len(hashes) == 1 else ''
        found = self.definitions.lookup(msgtype, graph_hash)
        if found is None:
            self._refuse(name, f'no definition of {msgtype} with the publisher\'s type hash '
                         f'{graph_hash}')
            return False
        qos, profiles = _qos_of(infos)
        writer = self._open()
        conn = writer.add_connection(name, msgtype, msgdef=found[0], rihs01=found[1],
                                     offered_qos_profiles=_bag_qos(profiles))
        self._conns[name] = conn
        self.counts[name] = 0
        self.types[name] = msgtype
        self._subs.append(self.node.create_subscription(
            cls, name, lambda data, topic=name: self._write(topic, data), qos, raw=True))
        self.log(f'recording {name} ({msgtype})')
        return True

    def _open(self):
        if self.writer is None:
            writer_cls, storage, writer_error = self._writer_types
            try:
                writer = writer_cls(self.out, version=STORAGE_VERSION,
                                    storage_plugin=storage.MCAP)
                writer.open()
            except (writer_error, OSError) as exc:
                raise RecordError(f'cannot create bag {self.out}: {exc}') from None
            self.writer = writer
        return self.writer

    def _write(self, topic, data):
        t_ns = self.node.get_clock().now().nanoseconds
        self.writer.write(self._conns[topic], t_ns, data)
        self.counts[topic] += 1
        if self.first_ns is None:
            self.first_ns = t_ns
        self.last_ns = t_ns

    # ------------------------------------------------------------------ running
    def run(self, duration=None, until=None):
        """Discover and record until ``duration`` seconds have passed, ``until()`` is true,
        or rclpy shuts down (SIGINT, SIGTERM)."""
        self.started = time.monotonic()
        next_look = self.started
        try:
            while rclpy.ok():
                now = time.monotonic()
                if duration is not None and now - self.started >= duration:
                    break
                if until is not None and until():
                    break
                if now >= next_look:
                    self.discover()
                    next_look = now + DISCOVERY_S
                self.executor.spin_once(timeout_sec=0.05)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass

    def close(self):
        """Close the bag (its index and metadata.yaml) and the node; the summary lines."""
        lines = []
        if self.writer is not None:
            self.writer.close()
            self.writer = None
            total = sum(self.counts.values())
            span = (self.last_ns - self.first_ns) * 1e-9 if self.first_ns is not None else 0.0
            lines.append(f'wrote {self.out}: {len(self.counts)} topics, {total} messages over '
                         f'{span:.2f} s')
            lines += [f'  {n:>7}  {topic} ({self.types[topic]})'
                      for topic, n in sorted(self.counts.items())]
        for sub in self._subs:
            self.node.destroy_subscription(sub)
        self._subs = []
        self.executor.remove_node(self.node)
        self.executor.shutdown()
        self.node.destroy_node()
        if self.own_context:
            rclpy.try_shutdown()
        return lines


def record(out, topics=None, duration=None, until=None, log=None, warn=None):
    """``cpg record``: record into ``out`` (see ``Recorder``); the topic -> count map.
    A ``RecordError`` when nothing matched (and then nothing was written)."""
    rec = Recorder(out, topics, log=log, warn=warn)
    try:
        rec.run(duration, until)
    finally:
        lines = rec.close()
    for line in lines:
        (log or print)(line)
    if not rec.counts:
        waited = time.monotonic() - rec.started
        what = ', '.join(p for p, _ in rec.patterns)
        raise RecordError(f'no publisher on any topic to record within {waited:.1f} s (is '
                          f'cpg_node running? topics: {what}): nothing written')
    return dict(rec.counts)
