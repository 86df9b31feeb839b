"""Chunk CRCs, salvage of truncated / corrupted bags, and ``ratatouille bag-check`` (issue 15)."""

from __future__ import annotations

import struct
import subprocess
import sys
import zlib
from pathlib import Path

import pytest

from ratatouille.bags.cli import check_bag
from ratatouille.bags.extract import BagError, extract_bag
from ratatouille.bags.mcap_scan import scan_bag
from ratatouille.bags.replay import read_messages, MUX_INPUTS
from ratatouille.bags.writer import BagWriter
from ratatouille.core.topics import TopicSpec

ROOT = Path(__file__).resolve().parents[1]
DATA_BAG = ROOT / "test" / "data" / "collect_session"


@pytest.fixture(scope="module")
def crc_bag(tmp_path_factory):
    """The CI session written again by the project's writer: a chunk per second of bag time."""
    msgs, types = [], {}
    scan_bag(DATA_BAG, sink=lambda c, t, raw: (msgs.append((t, c.topic, raw)), types.setdefault(c.topic, c.msgtype)))
    msgs.sort(key=lambda m: m[0])
    out = tmp_path_factory.mktemp("crc") / "s"
    with BagWriter(out, [TopicSpec(t, ty, "reliable", "") for t, ty in types.items()], flush_period=1e9) as w:
        last = msgs[0][0]
        for t, topic, raw in msgs:
            if t - last >= 1_000_000_000:
                w.flush()
                last = t
            w.write(topic, t, raw)
    return out, extract_bag(out)


def _mcap(bag):
    return next(Path(bag).glob("*.mcap"))


def test_writer_writes_a_verified_crc_for_every_chunk(crc_bag):
    bag, intact = crc_bag
    scan = scan_bag(bag)
    assert len(scan.chunks) >= 20 and all(c.status == "ok" for c in scan.chunks)
    data = _mcap(bag).read_bytes()
    for c in scan.chunks[:3]:                 # the CRC field itself, against the spec's definition
        (n,) = struct.unpack_from("<Q", data, c.offset + 1)
        usize, crc = struct.unpack_from("<QI", data, c.offset + 25)
        clen_at = c.offset + 9 + 28 + 4
        records = data[clen_at + 8: c.offset + 9 + n]
        assert len(records) == usize and crc == zlib.crc32(records) != 0
    assert intact.samples > 50 and not intact.damage
    # The original (rosbags' writer: CRC 0) extracts the same samples.
    assert extract_bag(DATA_BAG).samples == intact.samples
    assert check_bag(bag)[0] == 0


def test_flipped_bytes_in_a_chunk_name_it_and_the_rest_is_used(crc_bag, tmp_path):
    bag, intact = crc_bag
    scan = scan_bag(bag)
    victim = scan.chunks[len(scan.chunks) // 2]
    broken = tmp_path / "s"
    broken.mkdir()
    (broken / "metadata.yaml").write_bytes((bag / "metadata.yaml").read_bytes())
    data = bytearray(_mcap(bag).read_bytes())
    for k in range(200, 210):                 # inside the chunk's records
        data[victim.offset + k] ^= 0xFF
    (broken / _mcap(bag).name).write_bytes(bytes(data))
    res = extract_bag(broken)
    assert len(res.damage) == 1
    d = res.damage[0]
    assert f"chunk {victim.index}" in d and "CRC mismatch" in d
    assert f"{victim.start_ns * 1e-9:.3f}-{victim.end_ns * 1e-9:.3f}" in d
    assert 0 < res.samples < intact.samples
    # The messages of every other chunk are read unchanged.
    all_msgs = read_messages(bag, MUX_INPUTS)
    got = read_messages(broken, MUX_INPUTS)
    inside = [victim.start_ns * 1e-9 <= m.time <= victim.end_ns * 1e-9 for m in all_msgs]
    assert any(inside) and [m.raw for m in got] == [m.raw for m, x in zip(all_msgs, inside) if not x]
    code, lines = check_bag(broken)
    assert code == 1 and any("DAMAGE" in ln and f"chunk {victim.index}" in ln for ln in lines)


@pytest.mark.parametrize("fraction", [0.5, 0.9])
def test_truncated_bag_salvages_its_intact_chunks(crc_bag, tmp_path, fraction):
    bag, intact = crc_bag
    cut = tmp_path / "s"
    cut.mkdir()
    (cut / "metadata.yaml").write_bytes((bag / "metadata.yaml").read_bytes())
    data = _mcap(bag).read_bytes()
    (cut / _mcap(bag).name).write_bytes(data[: int(len(data) * fraction)])
    res = extract_bag(cut)
    assert 0 < res.samples < intact.samples
    assert any("truncated" in d and "lost" in d for d in res.damage)
    # The lost range runs from the last intact chunk to the bag's recorded end.
    scan = scan_bag(cut)
    (a, b, _), = [r for r in scan.lost_ranges() if "truncated" in r[2]]
    last_ok = max(c.end_ns for c in scan.chunks if c.usable) * 1e-9
    assert a == pytest.approx(last_ok) and b > a
    assert check_bag(cut)[0] == 1
    print(f"cut at {fraction:.0%}: {res.samples} of {intact.samples} samples; lost {a:.2f}-{b:.2f} s")


def test_bag_check_command(crc_bag, tmp_path):
    bag, intact = crc_bag

    def run(b):
        return subprocess.run([sys.executable, "-m", "ratatouille.cli", "bag-check", str(b)], capture_output=True,
                              text=True, cwd=ROOT, timeout=120)

    r = run(bag)
    assert r.returncode == 0, r.stderr
    assert "0 bad" in r.stdout and f"{intact.samples} samples" in r.stdout and "/vtr/odometry" in r.stdout
    assert r.stdout.rstrip().endswith("intact")
    dead = tmp_path / "dead"
    dead.mkdir()
    (dead / "metadata.yaml").write_bytes((bag / "metadata.yaml").read_bytes())
    (dead / _mcap(bag).name).write_bytes(_mcap(bag).read_bytes()[:300])
    r = run(dead)
    assert r.returncode == 2 and "UNUSABLE" in r.stdout and "no intact chunk" in r.stdout
    with pytest.raises(BagError, match="no intact chunk"):
        extract_bag(dead)
