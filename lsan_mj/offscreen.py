"""Starting off-screen OpenGL for a command that renders: EGL, else OSMesa.

Lives outside `lsan_mj.render` because importing that package imports mujoco, which fixes
its GL backend (``MUJOCO_GL``) at import and may fail there; `start` catches that too.
`lsan_mj.render.gl.start_lazily` is the same choice for rendering from Python, made at
the first frame.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from collections.abc import Callable

from lsan_mj.errors import UserError

__all__ = ["start"]

def start(argv: list[str], *, may_fall_back: bool,
          log: Callable[[str], None] = lambda line: None) -> int | None:
    """Start an off-screen GL context and say which one it is (lines to ``log``).

    EGL that cannot start, when ``may_fall_back`` (``MUJOCO_GL`` was not chosen by the
    user), falls back to OSMesa: the command ``lsan argv...`` re-runs in a child process
    with ``MUJOCO_GL=osmesa`` (the backend is fixed at import) and its exit status is
    returned. None: GL started, go on in this process. `UserError`: no GL at all.
    """
    backend = os.environ.get("MUJOCO_GL", "")
    try:
        from lsan_mj import render

        info = render.gl_info()
    except Exception as e:  # noqa: BLE001 (any GL start-up failure)
        reason = (str(e).strip().splitlines() or [type(e).__name__])[0]
        if backend == "egl" and may_fall_back and not os.environ.get("LSAN_GL_FALLBACK"):
            log(f"lsan: EGL could not start ({reason}); falling back to OSMesa "
                "(MUJOCO_GL=osmesa, software rendering)")
            env = dict(os.environ, MUJOCO_GL="osmesa", PYOPENGL_PLATFORM="osmesa",
                       LSAN_GL_FALLBACK="egl")
            return _run_child([sys.executable, "-m", "lsan_mj.cli", *argv], env)
        raise UserError(f"cannot start off-screen OpenGL with MUJOCO_GL={backend or '(unset)'}"
                        f": {reason}") from None
    log(f"lsan: rendering with {info.describe()}")
    if info.software:
        log("lsan: software rendering: shadows, anti-aliasing and the gradient sky off for "
            "speed unless the video's quality is high")
    return None


def _run_child(command: list[str], env: dict) -> int:
    """Run the command to its end and return its exit status. Ctrl-C reaches the child
    from the terminal (same process group), so it is ignored here; SIGTERM to this process
    is passed on. Either way the child stops as it would on its own: a playable video,
    what was computed kept."""
    proc = subprocess.Popen(command, env=env)
    try:  # after the spawn: an ignored SIGINT would be inherited
        old = (signal.signal(signal.SIGINT, signal.SIG_IGN),
               signal.signal(signal.SIGTERM, lambda *_: proc.send_signal(signal.SIGTERM)))
    except ValueError:  # not the main thread: leave signals alone
        return proc.wait()
    try:
        return proc.wait()
    finally:
        signal.signal(signal.SIGINT, old[0])
        signal.signal(signal.SIGTERM, old[1])
