"""Progress bars on stderr (tqdm): simulated seconds of a run, frames of a video."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable, Iterator

__all__ = ["seconds", "frames"]


@contextlib.contextmanager
def seconds(total: float, label: str, *, enabled: bool) -> Iterator[Callable | None]:
    """A bar of simulated seconds; yields ``update(t)`` (or None when not ``enabled``)."""
    if not enabled:
        yield None
        return
    from tqdm import tqdm

    with tqdm(total=round(total, 3), desc=label, unit="sim s", file=sys.stderr,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} sim s "
              "[{elapsed}<{remaining}]", leave=False) as bar:
        def update(t: float) -> None:
            bar.update(min(t, total) - bar.n)

        yield update


@contextlib.contextmanager
def frames(total: int, label: str, *, enabled: bool) -> Iterator[Callable | None]:
    """A bar of video frames; yields ``update(done, total, sim_time)`` (or None)."""
    if not enabled:
        yield None
        return
    from tqdm import tqdm

    with tqdm(total=total, desc=label, unit="frame", file=sys.stderr, leave=False,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| {n}/{total} frames"
              "{postfix} [{elapsed}<{remaining}, {rate_fmt}]") as bar:
        def update(done: int, _total: int, t: float) -> None:
            bar.set_postfix_str(f"sim {t:.1f} s", refresh=False)
            bar.update(done - bar.n)

        yield update
