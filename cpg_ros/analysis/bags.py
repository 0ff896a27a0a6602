"""Reading recorded bags: rosbag2 (MCAP or sqlite3, a bag directory or its one storage file)
and ROS 1 ``.bag`` files, through ``rosbags`` (pure Python, from pip; imported here only,
when a bag is read).

``Bag`` lists a bag's topics and yields the samples of a ``sensor_msgs/JointState`` topic
as plain values (``JointSample``), in the bag's order (by receive time). Every way a bag can
be unreadable (no such file, no ``metadata.yaml``, a truncated or corrupt file, a message
that does not decode, no such topic, a topic of another type) is a ``BagError``: one line
naming the bag and what is wrong.
"""

import struct
from dataclasses import dataclass
from pathlib import Path

from cpg_ros.errors import CpgError

JOINT_STATE = 'sensor_msgs/msg/JointState'
ROSBAGS = 'rosbags==0.11.9'   # as pinned in requirements.txt


class BagError(CpgError):
    """A bag that cannot be read as asked (one line)."""


@dataclass(frozen=True)
class BagTopic:
    name: str
    msgtype: str
    count: int


@dataclass(frozen=True)
class JointSample:
    """One JointState message: what ``JointStream.add`` takes, and when it was recorded."""

    names: list
    positions: object         # sequence of float
    n_velocity: int
    n_effort: int
    stamp: float              # header stamp, s
    received: float           # the bag's timestamp of the message (receive time), s


def _first_line(exc):
    text = str(exc.args[0] if getattr(exc, 'args', None) else exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def rosbags_modules():
    """``rosbags.highlevel`` and ``rosbags.typesys``, or a ``BagError`` saying how to get
    them."""
    try:
        from rosbags import highlevel, typesys
    except ImportError as exc:
        raise BagError(f'reading bags needs the rosbags package (pip install {ROSBAGS}): '
                       f'{exc}') from None
    return highlevel, typesys


class Bag:
    """An open bag (a context manager): ``topics``, ``joint_state_topic``,
    ``joint_states``."""

    def __init__(self, path):
        self.path = Path(path)
        highlevel, typesys = rosbags_modules()
        self._errors = (highlevel.AnyReaderError, typesys.TypesysError, OSError, KeyError,
                        ValueError, IndexError, AssertionError, EOFError, struct.error)
        where = self.path
        if not where.exists():
            raise BagError(f'no bag {where}: no such file or directory')
        if where.is_dir() and not (where / 'metadata.yaml').is_file():
            raise BagError(f'{where} is not a rosbag2 bag: it has no metadata.yaml (a '
                           'recording that did not finish?)')
        try:
            self.reader = highlevel.AnyReader(
                [where], default_typestore=typesys.get_typestore(typesys.Stores.ROS2_JAZZY))
            self.reader.open()
        except self._errors as exc:
            raise BagError(self._why(exc)) from None

    def _why(self, exc, what='cannot read'):
        msg = _first_line(exc)
        if 'end magic' in msg or 'unexpected end' in msg.lower() or isinstance(exc, EOFError):
            msg += ' (truncated: the recording did not finish?)'
        return f'{what} bag {self.path}: {msg}'

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def close(self):
        if self.reader is not None:
            try:
                self.reader.close()
            except self._errors:
                pass
            self.reader = None

    @property
    def topics(self):
        """Every topic: name -> ``BagTopic`` (type, message count)."""
        out = {}
        for c in self.reader.connections:
            old = out.get(c.topic)
            count = c.msgcount + (old.count if old else 0)
            out[c.topic] = BagTopic(c.topic, c.msgtype, count)
        return dict(sorted(out.items()))

    def joint_state_topic(self, topic=None):
        """The JointState topic to read: ``topic`` (checked; a relative name is taken from
        the root), else the bag's only one."""
        topics = self.topics
        js = [t for t in topics.values() if t.msgtype == JOINT_STATE]
        listing = ', '.join(t.name for t in js)
        if topic is not None:
            name = topic if topic.startswith('/') else '/' + topic
            if name not in topics:
                have = f'its JointState topics: {listing}' if js else \
                    f'it has no JointState topic; topics: {self._listing(topics)}'
                raise BagError(f'bag {self.path} has no topic {name} ({have})')
            if topics[name].msgtype != JOINT_STATE:
                raise BagError(f'topic {name} in bag {self.path} is '
                               f'{topics[name].msgtype}, not {JOINT_STATE}')
            return name
        if not js:
            raise BagError(f'bag {self.path} has no {JOINT_STATE} topic (topics: '
                           f'{self._listing(topics)})')
        if len(js) > 1:
            raise BagError(f'bag {self.path} has {len(js)} JointState topics ({listing}): '
                           'choose one with --topic')
        return js[0].name

    @staticmethod
    def _listing(topics):
        return ', '.join(f'{t.name} ({t.msgtype})' for t in topics.values()) or 'none'

    def joint_states(self, topic):
        """The messages of JointState ``topic`` as ``JointSample``s, in the bag's order."""
        conns = [c for c in self.reader.connections if c.topic == topic]
        n = 0
        try:
            for conn, t_ns, raw in self.reader.messages(connections=conns):
                n += 1
                msg = self.reader.deserialize(raw, conn.msgtype)
                stamp = msg.header.stamp
                yield JointSample(list(msg.name), msg.position, len(msg.velocity),
                                  len(msg.effort), stamp.sec + 1e-9 * stamp.nanosec,
                                  t_ns * 1e-9)
        except self._errors as exc:
            raise BagError(self._why(exc, f'message {n} of {topic}: cannot read')) from None
