"""The wire protocol (lsan_mj/hw/protocol.py): round trips, resynchronization, fuzz."""

import pytest
from hw_frames import MESSAGES, corpus
from hypothesis import given, settings
from hypothesis import strategies as st

from lsan_mj.hw import protocol as p

FUZZ_FRAMES = 120_000


def test_crc_is_ccitt_false():
    # The catalogued check value of CRC-16/CCITT-FALSE (init 0xFFFF, poly 0x1021).
    assert p.crc16(b"123456789") == 0x29B1


def test_example_frame_of_the_docs():
    # docs/protocol.md, "Examples": STOP as frame 7 (version 1, type 0x13, seq 7, length 0,
    # CRC 0x71D0; COBS replaces the length's zero by the distance to the next one).
    assert p.encode(p.Stop(), 7).hex(" ") == "04 01 13 07 03 71 d0 00"
    assert p.decode(bytes.fromhex("04011307 0371d0")) == (7, p.Stop())


@settings(max_examples=400, deadline=None)
@given(MESSAGES, st.integers(0, 255))
def test_round_trip_every_message(msg, seq):
    wire = p.encode(msg, seq)
    assert wire.endswith(b"\x00") and b"\x00" not in wire[:-1]
    assert len(wire) <= p.MAX_WIRE
    assert p.decode(wire[:-1]) == (seq, msg)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(MESSAGES, st.integers(0, 255)), min_size=1, max_size=5),
       st.binary(max_size=40), st.integers(1, 64))
def test_stream_resynchronizes_after_noise(frames, noise, chunk):
    """Noise before the frames costs at most one bad frame per zero-delimited piece; split
    anywhere, every frame comes out whole and in order."""
    wire = noise + b"\x00" + b"".join(p.encode(m, s) for m, s in frames)
    dec = p.StreamDecoder()
    out = []
    for k in range(0, len(wire), chunk):
        out += dec.feed(wire[k:k + chunk])
    good = [x for x in out if not isinstance(x, p.FrameError)]
    assert good[-len(frames):] == [(s, m) for m, s in frames]
    assert dec.bad <= noise.count(0) + 1


def test_version_and_type_refused_by_name():
    body = bytes((2, p.MsgType.STOP, 0, 0))
    frame = body + p.crc16(body).to_bytes(2, "big")
    from cobs import cobs

    with pytest.raises(p.FrameError) as e:
        p.decode(cobs.encode(frame))
    assert e.value.code == p.ErrorCode.BAD_VERSION and e.value.detail == 2
    body = bytes((1, 0x7E, 0, 0))
    with pytest.raises(p.FrameError) as e:
        p.decode(cobs.encode(body + p.crc16(body).to_bytes(2, "big")))
    assert e.value.code == p.ErrorCode.UNKNOWN_TYPE and e.value.detail == 0x7E


def test_oversized_junk_is_one_bad_frame():
    dec = p.StreamDecoder()
    out = dec.feed(b"\x01" * 5000) + dec.feed(b"\x00" + p.encode(p.Stop(), 1))
    assert [type(x) for x in out] == [p.FrameError, tuple]


def test_fuzz_python_decoder():
    """120,000 random and mutated frames: no exception escapes, every legal frame is
    accepted, no corrupted or random one is (each decodes to an error)."""
    stream, frames = corpus(FUZZ_FRAMES, seed=1)
    dec = p.StreamDecoder()
    out = dec.feed(stream)
    assert len(out) == len(frames)
    accepted = {"good": 0, "mutated": 0, "random": 0, "forged": 0}
    for (kind, data), item in zip(frames, out, strict=True):
        if not isinstance(item, p.FrameError):
            accepted[kind] += 1
            assert kind == "good", (kind, data.hex())  # nothing else is accepted
            assert p.encode(item[1], item[0])[:-1] == data
    n_good = sum(k == "good" for k, _ in frames)
    assert accepted == {"good": n_good, "mutated": 0, "random": 0, "forged": 0}
    assert n_good > 10_000 and dec.bad == FUZZ_FRAMES - n_good
