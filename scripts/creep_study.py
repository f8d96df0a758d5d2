"""Creep of a box resting below its friction angle on the twin (issue 3, item 1).

Soft contacts creep (MuJoCo docs, "Contact"). This measures it with the set-up of
tests/test_contact_physics.py (a 0.1 m, 1 kg box on a 4 m panel held tilted about y by its
actuators, default contact settings): 0.5 s to load the contact, then the mean downhill
speed over 2 s.

    python scripts/creep_study.py
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from test_contact_physics import _incline, _run  # noqa: E402


def main() -> None:
    for mu, tan in [(0.02, 0.01), (0.05, 0.04), (0.5, 0.25), (0.3, 0.29)]:
        m, d, downhill, start, _ = _incline("box", mu, tan)
        adr = m.jnt_qposadr[m.joint("obj_0").id]
        _run(m, d, 0.5, start, downhill, adr)
        p0 = d.qpos[adr : adr + 3].copy()
        _run(m, d, 2.0, start, downhill, adr)
        v = float(np.dot(d.qpos[adr : adr + 3] - p0, downhill)) / 2.0
        print(f"mu {mu:<5} tan(theta) {tan:<5} creep {v * 1e3:6.3f} mm/s "
              f"(timestep {m.opt.timestep} s)")


if __name__ == "__main__":
    main()
