"""Frames for the hardware-bridge tests: hypothesis strategies for every message, and a
seeded corpus of random and mutated frames for the fuzz tests (Python and C++)."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from lsan_mj.hw import protocol as p

u8 = st.integers(0, 255)
u16 = st.integers(0, 2**16 - 1)
u32 = st.integers(0, 2**32 - 1)
i32 = st.integers(-(2**31), 2**31 - 1)

MESSAGES = st.one_of(
    st.builds(p.Hello, u16),
    st.builds(p.Info, u8, u8, u16, u32, u32, u16,
              st.lists(st.tuples(u8, u8, u8, u8), max_size=58).map(tuple)),
    st.builds(p.Heartbeat, u32),
    st.builds(p.Ack, u8, u8),
    st.builds(p.Error, u8, u8, u8),
    st.builds(p.SetHeights, st.lists(u32, min_size=1, max_size=62).map(tuple)),
    st.builds(p.Heights, u32, st.lists(u32, min_size=1, max_size=61).map(tuple)),
    st.builds(p.Positions, u32, st.lists(st.tuples(i32, i32), max_size=30).map(tuple)),
    st.builds(p.Stop),
)
"""Every message type with every legal field value and length."""


def random_message(rng: np.random.Generator) -> p.Message:
    """A legal message of a random type with random fields (for the seeded corpus)."""
    k = int(rng.integers(9))
    r = lambda hi: int(rng.integers(hi))  # noqa: E731
    if k == 0:
        return p.Hello(r(2**16))
    if k == 1:
        cells = tuple(tuple(int(v) for v in rng.integers(256, size=4)) for _ in range(r(20)))
        return p.Info(r(256), r(256), r(2**16), r(2**32), r(2**32), r(2**16), cells)
    if k == 2:
        return p.Heartbeat(r(2**32))
    if k == 3:
        return p.Ack(r(256), r(256))
    if k == 4:
        return p.Error(r(256), r(256), r(256))
    if k == 5:
        return p.SetHeights(tuple(int(v) for v in rng.integers(2**32, size=1 + r(42))))
    if k == 6:
        return p.Heights(r(2**32), tuple(int(v) for v in rng.integers(2**32, size=1 + r(42))))
    if k == 7:
        xy = rng.integers(-(2**31), 2**31, size=(r(21), 2))
        return p.Positions(r(2**32), tuple((int(a), int(b)) for a, b in xy))
    return p.Stop()


def mutate(frame: bytes, rng: np.random.Generator) -> bytes:
    """A copy of one frame's COBS bytes (no delimiter) hit by a fault of a serial line:
    1-3 flipped bits, a changed, inserted or lost byte, truncation, or a lost delimiter (the
    frame runs into a repeat of itself). Never equal to the frame, never a zero in it (a
    zero would split it into other frames)."""
    b = bytearray(frame)
    while True:
        kind = int(rng.integers(6))
        c = bytearray(b)
        i = int(rng.integers(len(c)))
        if kind == 0:
            for _ in range(1 + int(rng.integers(3))):
                j = int(rng.integers(len(c)))
                c[j] ^= 1 << int(rng.integers(8))
        elif kind == 1:
            c[i] = int(rng.integers(1, 256))
        elif kind == 2:
            c.insert(i, int(rng.integers(1, 256)))
        elif kind == 3 and len(c) > 1:
            del c[i]
        elif kind == 4:
            c = c[: max(1, i)]
        else:
            c = c + c[i:]
        c = bytearray(v if v else 1 for v in c)
        if bytes(c) != frame and c:
            return bytes(c)


def forge(rng: np.random.Generator) -> bytes:
    """A frame with a correct CRC that breaks one rule above the CRC (COBS bytes)."""
    from cobs import cobs

    msg = random_message(rng)
    payload = msg.pack()
    version, mtype, length = p.VERSION, int(msg.TYPE), len(payload)
    rule = int(rng.integers(4))
    if rule == 0:
        version = int(rng.choice([v for v in range(256) if v != p.VERSION]))
    elif rule == 1:
        mtype = int(rng.choice([t for t in range(256) if t not in p.MESSAGES]))
    elif rule == 2:
        length = int(rng.choice([n for n in range(256) if n != len(payload)]))
    else:
        cut = int(rng.integers(1, 4))
        payload = payload[:-cut] if len(payload) >= cut else payload + b"\x01" * cut
        length = len(payload)
    body = bytes((version, mtype, int(rng.integers(256)), length)) + payload
    return cobs.encode(body + p.crc16(body).to_bytes(2, "big"))


def corpus(n: int, seed: int = 0) -> tuple[bytes, list[tuple[str, bytes]]]:
    """``n`` frames as one zero-delimited stream, and per frame ``(kind, cobs bytes)``:
    ``good`` (a legal frame), ``mutated`` (a legal frame hit by a line fault), ``random``
    (noise: random bytes without zeros) or ``forged`` (a correct CRC over a wrong version,
    an unknown type, a wrong length field or a payload of the wrong length)."""
    rng = np.random.default_rng(seed)
    frames: list[tuple[str, bytes]] = []
    for _ in range(n):
        u = rng.random()
        if u < 0.1:
            kind, data = "good", p.encode(random_message(rng), int(rng.integers(256)))[:-1]
        elif u < 0.15:
            kind, data = "forged", forge(rng)
        elif u < 0.7:
            good = p.encode(random_message(rng), int(rng.integers(256)))[:-1]
            kind, data = "mutated", mutate(good, rng)
        else:
            raw = rng.integers(1, 256, size=int(rng.integers(1, 300)), dtype=np.uint8)
            kind, data = "random", raw.tobytes()
        frames.append((kind, data))
    return b"".join(d + b"\x00" for _, d in frames), frames
