"""Builds of the firmware for the tests: the g++ host build, the AVR image, the simavr
runner (firmware/Makefile), each made once per test session into a temporary folder."""

from __future__ import annotations

import functools
import subprocess
import tempfile
from pathlib import Path

FIRMWARE = Path(__file__).resolve().parent.parent / "firmware"
_BUILD = Path(tempfile.mkdtemp(prefix="lsan-fw-"))


@functools.cache
def build(target: str) -> Path:
    """``make -C firmware TARGET`` into a temporary build folder; that folder back.
    A failed build fails the test with the compiler's output."""
    r = subprocess.run(["make", "-s", "-C", str(FIRMWARE), target, f"BUILD={_BUILD}"],
                       capture_output=True, text=True, check=False)
    if r.returncode:
        raise AssertionError(f"make {target} failed:\n{r.stdout}\n{r.stderr}")
    return _BUILD


def host_binary() -> Path:
    return build("host") / "fw_host"
