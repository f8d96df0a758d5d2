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


def device_command(kind: str) -> list[str]:
    """The command that serves the firmware on a pty and prints its path: ``host`` (the g++
    build) or ``simavr`` (the AVR image on a simulated Uno)."""
    if kind == "host":
        return [str(host_binary()), "--pty"]
    build("avr")
    b = build("sim")
    return [str(b / "uno_pty"), str(b / "lsan_surface.elf")]


def avr_sizes() -> dict[str, int]:
    """Section sizes of the AVR image, bytes (``avr-size -A``)."""
    elf = build("avr") / "lsan_surface.elf"
    out = subprocess.run(["avr-size", "-A", str(elf)], capture_output=True, text=True,
                         check=True).stdout
    sizes = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0].startswith(".") and parts[1].isdigit():
            sizes[parts[0]] = int(parts[1])
    return sizes
