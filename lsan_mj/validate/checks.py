"""Checks of sweep command values: one `UserError` line naming the value and the rule."""

from __future__ import annotations

from collections.abc import Sequence

from lsan_mj.errors import UserError

__all__ = ["positive", "choices", "in_range", "nonempty"]


def nonempty(flag: str, values: Sequence) -> None:
    if not values:
        raise UserError(f"{flag}: the grid is empty: give at least one value")


def positive(flag: str, values: Sequence[float]) -> None:
    nonempty(flag, values)
    for v in values:
        if not v > 0:
            raise UserError(f"{flag} {v:g}: must be > 0")


def in_range(flag: str, values: Sequence[float], lo: float, hi: float) -> None:
    nonempty(flag, values)
    for v in values:
        if not lo <= v <= hi:
            raise UserError(f"{flag} {v:g}: must be in [{lo:g}, {hi:g}]")


def choices(flag: str, values: Sequence[str], allowed: Sequence[str]) -> None:
    nonempty(flag, values)
    for v in values:
        if v not in allowed:
            raise UserError(f"{flag} {v!r}: unknown; allowed: {', '.join(allowed)}")
