"""Writing results: atomic writes (a result is either complete on disk or not there at
all), and the checks of output paths made before any work starts.

Symbolic links are written through: the file the link points to is replaced, the link
stays. An existing path that is not a regular file (a folder, a FIFO, a device, a socket)
is never replaced.
"""

from __future__ import annotations

import contextlib
import json
import os
import stat
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO, Any

from lsan_mj.errors import UserError

__all__ = ["AtomicPath", "atomic_open", "write_json", "write_text", "check_outputs",
           "check_output_dir", "exists"]


def exists(path: str | Path) -> bool:
    """Whether ``path`` exists; False, not an error, for a path the system cannot even look
    up (a name part over 255 bytes, a path over 4096); opening it then says why."""
    try:
        os.stat(path)
    except (OSError, ValueError):  # ValueError: a NUL byte in the name
        return False
    return True


def _target(path: str | Path) -> Path:
    """The file a write to ``path`` lands in: symbolic links followed."""
    return Path(os.path.realpath(path))


class AtomicPath:
    """A temporary file beside ``path`` for a writer that needs a file name (ffmpeg):
    `commit` renames it over ``path``, `discard` removes it; until then ``path`` is as it
    was (a result is either complete on disk or not there at all).

    Missing folders are created. A symbolic link is written through (its target is
    replaced). `FileExistsError` if ``path`` exists and is not a regular file.
    ``suffix``: the temporary file's ending (a writer that picks its format by the name).
    """

    def __init__(self, path: str | Path, *, suffix: str = ".tmp"):
        self.path = path = _target(path)
        if path.exists() and not path.is_file():
            raise FileExistsError(f"{path} exists and is not a regular file; not replacing it")
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=path.parent)
        os.close(fd)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; give the usual permissions
        self.tmp = Path(tmp)

    def commit(self) -> None:
        """The temporary file, synced, becomes ``path``."""
        with open(self.tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(self.tmp, self.path)

    def discard(self) -> None:
        """The temporary file removed; ``path`` untouched."""
        with contextlib.suppress(FileNotFoundError):
            os.unlink(self.tmp)


@contextlib.contextmanager
def atomic_open(path: str | Path, mode: str = "w") -> Iterator[IO]:
    """Open a temporary file beside ``path`` (`AtomicPath`); rename it over ``path`` on
    success only."""
    target = AtomicPath(path)
    try:
        with open(target.tmp, mode) as f:
            yield f
        target.commit()
    except BaseException:
        target.discard()
        raise


def write_json(path: str | Path, obj: Any) -> None:
    """Write ``obj`` as indented JSON, atomically."""
    with atomic_open(path) as f:
        json.dump(obj, f, indent=2, allow_nan=False)
        f.write("\n")


def write_text(path: str | Path, text: str) -> None:
    """Write ``text`` (UTF-8), atomically."""
    with atomic_open(path, "w") as f:
        f.write(text)


_KINDS = ((stat.S_ISREG, "a file"), (stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO"),
          (stat.S_ISCHR, "a device"), (stat.S_ISBLK, "a device"), (stat.S_ISSOCK, "a socket"))


def _kind(mode: int) -> str:
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def _writable_folder(folder: Path, flag: str, shown: str) -> None:
    """``folder`` (or, if missing, the nearest folder above it, where it will be created)
    takes new files; else `UserError`."""
    probe = folder
    while not exists(probe):
        if probe.parent == probe:
            break
        probe = probe.parent
    if probe != folder and probe.is_dir():
        _creatable(folder.relative_to(probe).parts, flag, shown)
    if not probe.is_dir():
        raise UserError(f"{flag} {shown}: {probe} is not a folder")
    try:
        fd, tmp = tempfile.mkstemp(prefix=".lsan-probe.", dir=probe)
        os.close(fd)
        os.unlink(tmp)
    except OSError as e:
        raise UserError(f"{flag} {shown}: cannot write in folder {probe} "
                        f"({e.strerror or e})") from None


def _creatable(parts: tuple[str, ...], flag: str, shown: str) -> None:
    """Each part of a path to create is a name the file system takes (at most 255 bytes)."""
    for part in parts:
        if len(os.fsencode(part)) > NAME_MAX:
            shown = shown if len(shown) <= 80 else shown[:60] + "..."
            raise UserError(f"{flag} {shown}: a name part of "
                            f"{len(os.fsencode(part))} bytes; at most {NAME_MAX}")


NAME_MAX = 255
"""Bytes of one part of a path (Linux ext4, XFS, tmpfs; macOS APFS: 255 UTF-8 bytes)."""


def check_outputs(outputs: Iterable[tuple[str, str | Path | None, tuple[str, ...]]]) -> None:
    """Refuse, before any work, outputs that could not be written at the end.

    Args:
      outputs: ``(flag, path, suffixes)`` per output (``path`` None: not asked for;
        ``suffixes`` the endings its writer can make, e.g. ``(".mp4",)``; empty: any).
    Raises:
      UserError: one line naming the flag, the path and what is wrong: a name that ends in
        a folder separator, a suffix the writer cannot make, an existing folder, FIFO,
        device or socket at the path (or at a symbolic link's target), a folder that
        cannot take files (read-only, not a folder), or two outputs on one file.
    """
    seen: dict[Path, str] = {}
    for flag, path, suffixes in outputs:
        if path is None:
            continue
        shown = str(path)
        if shown == "" or shown.endswith(os.sep):
            raise UserError(f"{flag} {shown!r}: names a folder; give a file name")
        _creatable(Path(path).parts, flag, shown)
        target = _target(path)
        if suffixes and target.suffix.lower() not in suffixes:
            raise UserError(f"{flag} {shown}: must end in " + " or ".join(suffixes)
                            + " (the file format written)")
        try:
            mode = os.stat(target).st_mode
        except (FileNotFoundError, NotADirectoryError):  # the folders are checked below
            mode = None
        except OSError as e:
            raise UserError(f"{flag} {shown}: cannot use this path ({e.strerror})") from None
        if mode is not None and not stat.S_ISREG(mode):
            raise UserError(f"{flag} {shown}: is {_kind(mode)}; give a file name (an existing "
                            "file is replaced, anything else never)")
        _writable_folder(target.parent, flag, shown)
        if target in seen:
            raise UserError(f"{flag} {shown}: the same file as {seen[target]}")
        seen[target] = flag


def check_output_dir(folder: str | Path, flag: str, files: Iterable[str] = ()) -> None:
    """Refuse, before any work, an output folder that could not take ``files``: it must
    be a folder (or be creatable), writable, and hold no non-file at those names."""
    folder = Path(folder)
    _creatable(folder.parts, flag, str(folder))
    if exists(folder) and not folder.is_dir():
        raise UserError(f"{flag} {folder}: is {_kind(os.stat(folder).st_mode)}, not a folder")
    _writable_folder(folder, flag, str(folder))
    check_outputs((f"{flag} file", folder / name, ()) for name in files)
