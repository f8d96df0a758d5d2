"""Starting off-screen OpenGL for a command that renders: EGL, else OSMesa.

Lives outside `lsan_mj.render` because importing that package imports mujoco, which fixes
its GL backend (``MUJOCO_GL``) at import and may fail there; `start` catches that too.
"""

from __future__ import annotations

import os
import subprocess
import sys

from lsan_mj.errors import UserError

__all__ = ["start"]


def start(argv: list[str], *, may_fall_back: bool) -> int | None:
    """Start an off-screen GL context and say on stderr which one it is.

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
            print(f"lsan: EGL could not start ({reason}); falling back to OSMesa "
                  "(MUJOCO_GL=osmesa, software rendering)", file=sys.stderr)
            env = dict(os.environ, MUJOCO_GL="osmesa", PYOPENGL_PLATFORM="osmesa",
                       LSAN_GL_FALLBACK="egl")
            return subprocess.run([sys.executable, "-m", "lsan_mj.cli", *argv],
                                  env=env, check=False).returncode
        raise UserError(f"cannot start off-screen OpenGL with MUJOCO_GL={backend or '(unset)'}"
                        f": {reason}") from None
    print(f"lsan: rendering with {info.describe()}", file=sys.stderr)
    if info.software:
        print("lsan: software rendering: shadows and anti-aliasing off for speed",
              file=sys.stderr)
    return None
