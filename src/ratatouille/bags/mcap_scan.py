"""Reading rosbag2 MCAP bags chunk by chunk: CRCs verified, damaged files salvaged.

rosbags' reader trusts the summary at the end of a file: a file cut short (a robot losing power)
has none and is rejected whole, and it never checks a chunk's CRC, so flipped bytes inside a chunk
come back as (wrong) message values. This module reads a file's records *sequentially* from its
header, without needing the summary or footer:

* every chunk whose ``uncompressed_crc`` is set (the project's writer sets it, rosbag2 does too) is
  verified; one that fails is reported (file, index, message time range from its record header)
  and skipped, and the rest of the file is used;
* a record that cannot be parsed (bytes flipped in a length field) makes the scan look for the
  next chunk record whose CRC verifies, and go on from there;
* a file that ends early (truncated) gives every complete chunk before the cut; the partial chunk
  and what ``metadata.yaml`` says came after it are reported as lost.

Schemas and channels are taken from wherever they appear (the chunks, the data section, the
summary if it is intact). The MCAP record layout is that of the specification
(https://mcap.dev/spec); compression "" (the project's writer), "zstd" and "lz4" when their
Python packages are installed.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import yaml

MAGIC = b"\x89MCAP0\r\n"
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06
OP_DATA_END = 0x0F


class ScanError(Exception):
    """The bag cannot be read at all (no file, no MCAP header, broken metadata.yaml)."""


@dataclass
class Chunk:
    """One chunk record of a file as the scan found it."""

    file: str
    index: int                 # position among the file's chunks, from 0
    offset: int
    start_ns: int
    end_ns: int
    status: str                # "ok" (CRC verified), "unchecked" (CRC 0: none written), "bad", "truncated"
    messages: int = 0
    reason: str = ""

    @property
    def usable(self) -> bool:
        return self.status in ("ok", "unchecked")

    def describe(self) -> str:
        return (f"{self.file} chunk {self.index} (byte {self.offset}, messages "
                f"{self.start_ns * 1e-9:.3f}-{self.end_ns * 1e-9:.3f} s): {self.reason or self.status}")


@dataclass
class ChannelInfo:
    id: int
    topic: str
    msgtype: str
    encoding: str
    offered_qos_profiles: str = ""


@dataclass
class FileScan:
    path: Path
    chunks: list = field(default_factory=list)
    channels: dict = field(default_factory=dict)     # id -> ChannelInfo
    summary: bool = False                            # a footer and data-end record were found
    truncated_at: int | None = None                  # byte where the file ended inside a record
    problems: list = field(default_factory=list)


@dataclass
class BagScan:
    """The whole bag: its files, their chunks, and what was lost."""

    bag: str
    files: list = field(default_factory=list)
    metadata: dict | None = None

    @property
    def chunks(self) -> list:
        return [c for f in self.files for c in f.chunks]

    @property
    def bad_chunks(self) -> list:
        return [c for c in self.chunks if not c.usable]

    @property
    def damaged(self) -> bool:
        return bool(self.bad_chunks) or any(f.truncated_at is not None or f.problems or not f.summary
                                            for f in self.files)

    def lost_ranges(self) -> list[tuple[float, float, str]]:
        """``(start_s, end_s, why)`` of what could not be read."""
        out = [(c.start_ns * 1e-9, c.end_ns * 1e-9, c.describe()) for c in self.bad_chunks]
        for f in self.files:
            if f.truncated_at is None:
                continue
            last = max((c.end_ns for c in f.chunks if c.usable), default=None)
            meta_start, meta_end = _meta_file_range(self.metadata, f.path.name)
            last = meta_start if last is None else last
            if last is not None and meta_end is not None and meta_end > last:
                out.append((last * 1e-9, meta_end * 1e-9,
                            f"{f.path.name} truncated at byte {f.truncated_at}: messages after the last "
                            f"intact chunk (up to the end metadata.yaml records) are lost"))
        return out

    def report_lines(self) -> list[str]:
        lines = []
        for f in self.files:
            lines += [f"{f.path.name}: {p}" for p in f.problems]
        lines += [f"lost {a:.3f}-{b:.3f} s: {why}" for a, b, why in self.lost_ranges()]
        return lines


def _meta_file_range(metadata: dict | None, name: str) -> tuple[int | None, int | None]:
    for f in (metadata or {}).get("files") or []:
        if f.get("path") == name:
            start = (f.get("starting_time") or {}).get("nanoseconds_since_epoch", 0)
            return start, start + (f.get("duration") or {}).get("nanoseconds", 0)
    return None, None


def _decompress(compression: str, data: bytes, size: int) -> bytes:
    if compression == "":
        return data
    if compression == "zstd":
        import zstandard
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == "lz4":
        import lz4.frame
        return lz4.frame.decompress(data)
    raise ValueError(f"unknown chunk compression {compression!r}")


def _string(buf, pos: int) -> tuple[str, int]:
    (n,) = struct.unpack_from("<I", buf, pos)
    if pos + 4 + n > len(buf):
        raise ValueError("string past the end of its record")
    return bytes(buf[pos + 4:pos + 4 + n]).decode(), pos + 4 + n


def _schema_name(body) -> tuple[int, str]:
    (sid,) = struct.unpack_from("<H", body, 0)
    name, _ = _string(body, 2)
    return sid, name


def _channel(body, schemas: dict) -> ChannelInfo:
    cid, sid = struct.unpack_from("<HH", body, 0)
    topic, p = _string(body, 4)
    enc, p = _string(body, p)
    (mlen,) = struct.unpack_from("<I", body, p)
    meta, q, end = {}, p + 4, p + 4 + mlen
    while q < end:
        k, q = _string(body, q)
        v, q = _string(body, q)
        meta[k] = v
    return ChannelInfo(cid, topic, schemas.get(sid, ""), enc, meta.get("offered_qos_profiles", ""))


def _parse_chunk(body):
    """``(start, end, crc, records bytes or None, why)`` of a chunk record body."""
    start, end, usize, crc = struct.unpack_from("<QQQI", body, 0)
    comp, p = _string(body, 28)
    (clen,) = struct.unpack_from("<Q", body, p)
    if p + 8 + clen != len(body):
        return start, end, crc, None, "chunk lengths inconsistent"
    data = _decompress(comp, bytes(body[p + 8:]), usize)
    if len(data) != usize:
        return start, end, crc, None, "uncompressed size mismatch"
    return start, end, crc, data, ""


def _records(data, pos: int = 0):
    """Yield ``(opcode, body memoryview)`` of consecutive records; raises ValueError when one
    runs past the end."""
    mv = memoryview(data)
    while pos < len(data):
        if pos + 9 > len(data):
            raise ValueError("record header past the end")
        op = data[pos]
        (n,) = struct.unpack_from("<Q", data, pos + 1)
        if pos + 9 + n > len(data):
            raise ValueError("record past the end")
        yield op, mv[pos + 9:pos + 9 + n]
        pos += 9 + n


def _resync(data: bytes, pos: int) -> int | None:
    """The offset of the next chunk record after ``pos`` that parses and whose CRC verifies."""
    q = pos
    while True:
        q = data.find(b"\x06", q + 1)
        if q < 0 or q + 9 > len(data):
            return None
        (n,) = struct.unpack_from("<Q", data, q + 1)
        if n < 40 or q + 9 + n > len(data):
            continue
        try:
            _, _, crc, recs, why = _parse_chunk(memoryview(data)[q + 9:q + 9 + n])
        except Exception:  # noqa: BLE001 - not a chunk here
            continue
        if not why and crc and zlib.crc32(recs) == crc:
            return q


def scan_file(path, want=None, sink=None) -> FileScan:
    """Scan one MCAP file. ``sink(channel, log_time_ns, data)`` receives the messages of usable
    chunks whose channel passes ``want(channel)`` (all when None), in file order."""
    path = Path(path)
    data = path.read_bytes()
    fs = FileScan(path)
    if not data.startswith(MAGIC):
        raise ScanError(f"{path.name}: not an MCAP file (bad magic)")
    schemas: dict[int, str] = {}
    pending = []                        # messages before their channel was seen: none expected
    pos, index = len(MAGIC), 0
    while pos < len(data):
        if pos + 9 > len(data):
            fs.truncated_at = pos
            break
        op = data[pos]
        (n,) = struct.unpack_from("<Q", data, pos + 1)
        if op == 0 or op > 0x10 or pos + 9 + n > len(data):
            if pos + 9 + n > len(data) and op == OP_CHUNK and n < (1 << 40):
                # The file ends inside this chunk: cut short.
                ch = Chunk(path.name, index, pos, 0, 0, "truncated", reason="file ends inside the chunk")
                if pos + 9 + 16 <= len(data):
                    ch.start_ns, ch.end_ns = struct.unpack_from("<QQ", data, pos + 9)
                fs.chunks.append(ch)
                fs.truncated_at = len(data)
                break
            if pos + 9 + n > len(data) and op in (OP_MESSAGE, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C, 0x0D, 0x0E):
                fs.truncated_at = len(data)
                break
            nxt = _resync(data, pos)
            fs.problems.append(f"unreadable record at byte {pos}" + (f", resumed at byte {nxt}" if nxt else
                                                                       ", nothing readable after it"))
            if nxt is None:
                break
            pos = nxt
            continue
        body = memoryview(data)[pos + 9:pos + 9 + n]
        if op == OP_CHUNK:
            ch = Chunk(path.name, index, pos, 0, 0, "bad")
            index += 1
            fs.chunks.append(ch)
            try:
                ch.start_ns, ch.end_ns, crc, recs, why = _parse_chunk(body)
            except Exception as exc:  # noqa: BLE001 - a damaged chunk record
                recs, why, crc = None, f"chunk record unreadable ({exc})", 0
            if recs is None:
                ch.reason = why
            elif crc and zlib.crc32(recs) != crc:
                ch.reason = f"CRC mismatch (recorded {crc:08x}, computed {zlib.crc32(recs):08x})"
            else:
                batch = []
                try:
                    for rop, rbody in _records(recs):
                        if rop == OP_SCHEMA:
                            sid, name = _schema_name(rbody)
                            schemas[sid] = name
                        elif rop == OP_CHANNEL:
                            c = _channel(rbody, schemas)
                            fs.channels.setdefault(c.id, c)
                        elif rop == OP_MESSAGE:
                            cid, _, log_time, _ = struct.unpack_from("<HIQQ", rbody, 0)
                            batch.append((cid, log_time, bytes(rbody[22:])))
                    ch.status = "ok" if crc else "unchecked"
                except Exception as exc:  # noqa: BLE001 - records inside a CRC-less chunk broken
                    ch.reason = f"records unreadable ({exc})"
                if ch.usable:
                    ch.messages = len(batch)
                    pending.append(batch)
        elif op == OP_SCHEMA:
            try:
                sid, name = _schema_name(body)
                schemas.setdefault(sid, name)
            except Exception:  # noqa: BLE001
                fs.problems.append(f"unreadable schema record at byte {pos}")
        elif op == OP_CHANNEL:
            try:
                c = _channel(body, schemas)
                fs.channels.setdefault(c.id, c)
            except Exception:  # noqa: BLE001
                fs.problems.append(f"unreadable channel record at byte {pos}")
        elif op == OP_MESSAGE:
            cid, _, log_time, _ = struct.unpack_from("<HIQQ", body, 0)
            pending.append([(cid, log_time, bytes(body[22:]))])
        elif op in (OP_FOOTER, OP_DATA_END):
            # The data section ends here; what follows is the summary, which is not needed.
            # Check the footer (opcode, length 20, closing magic) is where it must be.
            foot = len(data) - len(MAGIC) - 29
            fs.summary = (data.endswith(MAGIC) and foot >= pos and data[foot] == OP_FOOTER
                          and struct.unpack_from("<Q", data, foot + 1)[0] == 20)
            if not fs.summary:
                fs.problems.append("summary or footer damaged (the data section is complete)")
            break
        pos += 9 + n
    if pos >= len(data) and not fs.summary and fs.truncated_at is None and not fs.problems:
        fs.problems.append("no footer (file incomplete)")
    unknown = 0
    for batch in pending:
        for cid, t, raw in batch:
            c = fs.channels.get(cid)
            if c is None:
                unknown += 1
            elif sink is not None and (want is None or want(c)):
                sink(c, t, raw)
    if unknown:
        fs.problems.append(f"{unknown} messages of channels whose definition was lost")
    return fs


def read_metadata(bag: Path) -> dict | None:
    """``rosbag2_bagfile_information`` of a bag directory (None for a bare .mcap file)."""
    if bag.is_file():
        return None
    meta = bag / "metadata.yaml"
    if not meta.exists():
        raise ScanError("no metadata.yaml in the bag directory" if bag.is_dir() else "no such bag")
    try:
        info = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
    except Exception as exc:  # noqa: BLE001 - any broken metadata
        raise ScanError(f"metadata.yaml is not valid rosbag2 metadata YAML ({type(exc).__name__}: {exc})") from exc
    if info.get("storage_identifier", "mcap") != "mcap":
        raise ScanError(f"storage {info.get('storage_identifier')!r} is not MCAP")
    return info


def scan_bag(bag, want=None, sink=None) -> BagScan:
    """Scan every file of a bag (directory with metadata.yaml, or one .mcap file)."""
    bag = Path(bag)
    if not bag.exists():
        raise ScanError("no such bag")
    info = read_metadata(bag)
    scan = BagScan(str(bag), metadata=info)
    paths = [bag] if info is None else [bag / p for p in info.get("relative_file_paths") or []]
    if not paths:
        raise ScanError("metadata.yaml lists no files")
    for p in paths:
        if not p.exists():
            fs = FileScan(p, problems=["file missing"])
            fs.truncated_at = 0
            scan.files.append(fs)
            continue
        scan.files.append(scan_file(p, want, sink))
    return scan
