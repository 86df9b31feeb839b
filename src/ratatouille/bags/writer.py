"""A rosbag2 MCAP writer that keeps the bag readable while it records, on rosbags.

rosbags' :class:`~rosbags.rosbag2.Writer` writes the MCAP summary and ``metadata.yaml`` only at
``close()``: a recorder killed with SIGKILL would leave a file without a footer and no
metadata, which nothing opens. :class:`BagWriter` reuses rosbags' MCAP record writer
(:class:`~rosbags.rosbag2.storage_mcap.McapWriter`) but *checkpoints* every ``flush_period``:
the messages since the last checkpoint (as chunks), then a complete summary and footer, go to
disk in one write at the end of the data section, overwriting the previous summary; then
``metadata.yaml`` is replaced atomically. So at any moment the files on disk are a complete
bag up to the last checkpoint (about a second), which ``ros2 bag info``, Foxglove and
rosbags' ``AnyReader`` open as they are.

Layout and metadata follow ``ros2 bag record -s mcap``: one directory ``NAME/`` with
``NAME_0.mcap``, ``NAME_1.mcap``, ... (a new file when ``split_size`` bytes or
``split_duration`` seconds are reached) and a version 9 ``metadata.yaml`` listing every file.
Topic names are stored as given (the recorder gives full names). Each topic carries the QoS
profiles its publishers offered (``offered_qos``, :meth:`BagWriter.set_offered_qos`), in
``metadata.yaml`` and in its MCAP channel, and the channel carries the type's RIHS01 hash as
``topic_type_hash`` (rosbags' own MCAP writer writes neither). A topic's channel is created in
each file at its first message there; its offers are fixed from its first message on (a
channel may not change, and rosbags reads a topic only where the channel's offers equal the
metadata's), before that they may still be set.

Every chunk carries the CRC32 of its records (``uncompressed_crc``), which rosbags' writer
leaves 0; :mod:`ratatouille.bags.mcap_scan` verifies it.

Write errors (a full disk, ``EFBIG``): the failed checkpoint is undone by rewriting the
previous summary over its own, already allocated bytes, and :class:`BagWriteError` is raised;
the bag keeps everything up to the previous checkpoint.
"""

from __future__ import annotations

import errno
import os
import struct
import time
import zlib
from pathlib import Path

import yaml
from io import BytesIO
from typing import Mapping, Sequence

from rosbags.interfaces import Connection, ConnectionExtRosbag2, MessageDefinition, MessageDefinitionFormat, Qos
from rosbags.rosbag2.enums import CompressionMode
from rosbags.rosbag2.storage_mcap import Channel, McapWriter, write_channel, write_string

from ratatouille.core.topics import TopicSpec
from .qos import offers_metadata, offers_yaml
from .types import msgdef_and_hash

ROS_DISTRO = "jazzy"


class BagWriteError(OSError):
    """Writing failed (disk full, file too large, ...); the bag is intact up to the last flush."""


class _Buffer:
    """An in-memory stand-in for the file whose ``tell()`` counts from ``base``.

    rosbags' record writer takes file offsets from ``tell()``; buffering at the right base
    offset lets it compose chunks and summaries that are then written in one go.
    """

    def __init__(self, base: int):
        self.base = base
        self.data = bytearray()

    def write(self, b) -> int:
        self.data += b
        return len(b)

    def tell(self) -> int:
        return self.base + len(self.data)

    def close(self) -> None:
        pass


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        if n <= 0:
            raise OSError(errno.ENOSPC, "short write")
        view = view[n:]


class _CheckpointedMcap(McapWriter):
    """One MCAP file whose summary is rewritten at every :meth:`checkpoint`."""

    def __init__(self, path: Path):
        # rosbags names its file DIR/DIR.mcap; ros2 bag's split files are DIR/DIR_i.mcap.
        super().__init__(path.parent, CompressionMode.NONE)
        self.bio.close()
        self.path.rename(path)
        self.path = path
        self.fd = os.open(path, os.O_RDWR)
        self.data_end = os.lseek(self.fd, 0, os.SEEK_END)   # after the header record
        self.bio = _Buffer(self.data_end)
        self.summary = b""
        self.closed = False

    def add_connection(self, connection: Connection, offered_qos_profiles: str) -> None:
        """rosbags' channel record plus ``topic_type_hash`` in its metadata, as rosbag2 writes it."""
        metadata = BytesIO()
        write_string(metadata, "offered_qos_profiles")
        write_string(metadata, offered_qos_profiles)
        if connection.digest:
            write_string(metadata, "topic_type_hash")
            write_string(metadata, connection.digest)
        self.channels.append(Channel(connection.id, connection.msgtype, connection.topic,
                                     connection.ext.serialization_format, metadata.getvalue()))
        self.channel_stats[connection.id] = 0
        write_channel(self.chunk.bio, self.channels[-1], self.schemas)

    def close_chunk(self) -> None:
        """rosbags' chunk record, with its ``uncompressed_crc`` set (rosbags writes 0: none).

        The CRC32 of the chunk's records, as the MCAP specification defines it, lets readers
        (:mod:`ratatouille.bags.mcap_scan`) detect and skip a damaged chunk.
        """
        crc = zlib.crc32(self.chunk.bio.getvalue())
        start = len(self.bio.data)
        super().close_chunk()
        # opcode (1) + length (8) + message_start_time, message_end_time, uncompressed_size (3 x 8)
        self.bio.data[start + 33:start + 37] = struct.pack("<I", crc)

    @property
    def size(self) -> int:
        return self.data_end + len(self.bio.data) + self.chunk.bio.tell()

    def checkpoint(self, metadata_text: str) -> None:
        """Write pending chunks and a fresh summary + footer (one write); raises OSError."""
        if self.chunk.msgs:
            self.close_chunk()
        if self.summary and not self.bio.data:
            return                                   # nothing new since the last checkpoint
        data, new_end = bytes(self.bio.data), self.bio.tell()
        self.bio = summary = _Buffer(new_end)
        McapWriter.close(self, 9, metadata_text)     # rosbags writes summary + footer to the buffer
        self.bio = _Buffer(new_end)
        try:
            os.lseek(self.fd, self.data_end, os.SEEK_SET)
            _write_all(self.fd, data + bytes(summary.data))
        except OSError:
            # Put the previous summary back over its own bytes (no new space needed).
            if self.summary:
                os.lseek(self.fd, self.data_end, os.SEEK_SET)
                _write_all(self.fd, self.summary)
            os.ftruncate(self.fd, self.data_end + len(self.summary))
            self.bio = _Buffer(self.data_end)
            raise
        self.data_end, self.summary = new_end, bytes(summary.data)

    def finish(self, metadata_text: str) -> None:
        if not self.closed:
            try:
                self.checkpoint(metadata_text)
            finally:
                os.close(self.fd)
                self.closed = True


class BagWriter:
    """Records serialized messages of ``topics`` into a rosbag2 MCAP bag at ``path``.

    Parameters
    ----------
    path : path
        The bag directory; must not exist.
    topics : sequence of TopicSpec
        Every topic that may be written (each becomes a connection of every file).
    split_size : int
        Start a new file past this many bytes (0: never).
    split_duration : float
        Start a new file when a file spans this many seconds of message time (0: never).
    flush_period : float
        Wall seconds between checkpoints (what a SIGKILL can lose).
    custom_data : dict, optional
        ``custom_data`` of ``metadata.yaml`` (strings).
    offered_qos : mapping, optional
        Topic -> the QoS profiles its publishers offered (``ratatouille.bags.qos``); topics
        without stay ``[]`` until :meth:`set_offered_qos`.
    """

    def __init__(self, path, topics, split_size: int = 0, split_duration: float = 0.0,
                 flush_period: float = 1.0, custom_data: dict | None = None,
                 offered_qos: Mapping[str, Sequence[Qos]] | None = None):
        self.path = Path(path)
        if self.path.exists():
            raise FileExistsError(f"{self.path} exists already: not overwriting a bag")
        self.topics: dict[str, TopicSpec] = {t.name: t for t in topics}
        self.split_size, self.split_duration_ns = int(split_size), int(split_duration * 1e9)
        self.flush_period = float(flush_period)
        self.custom_data = {str(k): str(v) for k, v in (custom_data or {}).items()}
        self._defs = {t.msgtype: msgdef_and_hash(t.msgtype) for t in self.topics.values()}
        self.offered: dict[str, list] = {name: list((offered_qos or {}).get(name, ())) for name in self.topics}
        self.fixed: set[str] = set()       # topics whose offers are in a channel already
        self.path.mkdir(parents=True)
        self.files: list[dict] = []        # per file: path, start, end, count
        self.counts = {name: 0 for name in self.topics}
        self.failed: str | None = None
        self._file: _CheckpointedMcap | None = None
        self._conns: dict[str, Connection] = {}
        self._last_flush = time.monotonic()
        self._open_file()

    # ------------------------------------------------------------------ files
    def _open_file(self) -> None:
        name = f"{self.path.name}_{len(self.files)}.mcap"
        f = _CheckpointedMcap(self.path / name)
        self._conns = {}
        self._file = f
        self.files.append({"path": name, "start": None, "end": None, "count": 0})
        self._checkpoint()

    def _connection(self, topic: str) -> Connection:
        """The topic's connection in the current file, created (schema, channel) on first use."""
        conn = self._conns.get(topic)
        if conn is None:
            t = self.topics[topic]
            text, digest = self._defs[t.msgtype]
            conn = Connection(id=list(self.topics).index(topic) + 1, topic=t.name, msgtype=t.msgtype,
                              msgdef=MessageDefinition(MessageDefinitionFormat.MSG, text), digest=digest,
                              msgcount=0, ext=ConnectionExtRosbag2("cdr", list(self.offered[topic])), owner=self)
            if t.msgtype not in {s.name for s in self._file.schemas}:
                self._file.add_msgtype(conn)
            self._file.add_connection(conn, offers_yaml(self.offered[topic]))
            self._conns[topic] = conn
            self.fixed.add(topic)
        return conn

    def set_offered_qos(self, topic: str, offers: Sequence[Qos]) -> bool:
        """Record the QoS profiles ``topic``'s publishers offer; False (nothing changed) once the
        topic has a channel, whose offers cannot change. KeyError for an unknown topic."""
        if topic not in self.topics:
            raise KeyError(topic)
        if topic in self.fixed:
            return False
        self.offered[topic] = list(offers)
        return True

    def _rotate(self) -> None:
        self._file.finish(self._metadata_text())
        self._write_metadata()
        self._open_file()

    # ------------------------------------------------------------------ writing
    def write(self, topic: str, timestamp_ns: int, data: bytes) -> None:
        """Append one CDR-serialized message; checkpoints when ``flush_period`` has passed.

        Raises
        ------
        BagWriteError
            The disk is full or the file cannot grow; the bag is intact up to the last flush.
        KeyError
            ``topic`` is not one of the writer's topics.
        """
        if self.failed:
            raise BagWriteError(self.failed)
        if topic not in self.topics:
            raise KeyError(topic)
        cur = self.files[-1]
        if cur["count"] and ((self.split_size and self._file.size >= self.split_size) or
                             (self.split_duration_ns and timestamp_ns - cur["start"] >= self.split_duration_ns)):
            self._guard(self._rotate)
            cur = self.files[-1]
        self._file.write(self._connection(topic), int(timestamp_ns), data)
        cur["start"] = timestamp_ns if cur["start"] is None else min(cur["start"], timestamp_ns)
        cur["end"] = timestamp_ns if cur["end"] is None else max(cur["end"], timestamp_ns)
        cur["count"] += 1
        self.counts[topic] += 1
        if time.monotonic() - self._last_flush >= self.flush_period:
            self.flush()

    def flush(self) -> None:
        """Checkpoint now: everything written so far becomes readable on disk."""
        if self.failed:
            raise BagWriteError(self.failed)
        self._guard(self._checkpoint)

    def _checkpoint(self) -> None:
        self._file.checkpoint(self._metadata_text())
        self._write_metadata()
        self._last_flush = time.monotonic()

    def _guard(self, action) -> None:
        try:
            action()
        except OSError as exc:
            self.failed = (f"cannot write bag {self.path}: {exc.strerror or exc} (errno {exc.errno}); "
                           f"recording stopped, the bag is intact up to the last flush")
            raise BagWriteError(exc.errno, self.failed) from exc

    def close(self) -> None:
        """Final checkpoint and metadata; safe to call twice or after a failure."""
        if self._file is None:
            return
        f, self._file = self._file, None
        if self.failed:
            if not f.closed:
                os.close(f.fd)
                f.closed = True
            return
        try:
            f.finish(self._metadata_text())
            self._write_metadata()
        except OSError as exc:
            self.failed = f"cannot finish bag {self.path}: {exc}"
            raise BagWriteError(exc.errno, self.failed) from exc

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ------------------------------------------------------------------ metadata
    @property
    def message_count(self) -> int:
        return sum(self.counts.values())

    def _info(self) -> dict:
        starts = [f["start"] for f in self.files if f["start"] is not None]
        ends = [f["end"] for f in self.files if f["end"] is not None]
        start = min(starts) if starts else 0
        return {
            "version": 9,
            "storage_identifier": "mcap",
            "relative_file_paths": [f["path"] for f in self.files],
            "duration": {"nanoseconds": (max(ends) - start) if ends else 0},
            "starting_time": {"nanoseconds_since_epoch": start},
            "message_count": self.message_count,
            "topics_with_message_count": [
                {"topic_metadata": {"name": t.name, "type": t.msgtype, "serialization_format": "cdr",
                                    "offered_qos_profiles": offers_metadata(self.offered[t.name]),
                                    "type_description_hash": self._defs[t.msgtype][1]},
                 "message_count": self.counts[t.name]}
                for t in self.topics.values()],
            "compression_format": "",
            "compression_mode": "",
            "files": [{"path": f["path"],
                       "starting_time": {"nanoseconds_since_epoch": f["start"] or 0},
                       "duration": {"nanoseconds": (f["end"] - f["start"]) if f["start"] is not None else 0},
                       "message_count": f["count"]} for f in self.files],
            "custom_data": self.custom_data or None,
            "ros_distro": ROS_DISTRO,
        }

    def _metadata_text(self) -> str:
        return yaml.safe_dump(self._info(), sort_keys=False)

    def _write_metadata(self) -> None:
        text = yaml.safe_dump({"rosbag2_bagfile_information": self._info()}, sort_keys=False)
        tmp = self.path / "metadata.yaml.tmp"
        tmp.write_text(text)
        os.replace(tmp, self.path / "metadata.yaml")   # atomic: readers see the old or the new
