"""Creep below the friction angle and friction above it, in both `[twin] contact` modes
(issue 3 item 1, issue 7 item 1).

Soft contacts creep (MuJoCo docs, "Contact"). This measures it with the set-up of
tests/test_contact_physics.py (a 0.1 m, 1 kg box on a 4 m panel held tilted about y by its
actuators): 0.5 s to load the contact, then the mean downhill speed over 2 s, with the box
on the seam of the panel's plate and a corner shoe's plate (y = 2 m, the test's default
place) and on the panel's own plate (y = 1 m). Above the friction angle, the effective
friction coefficient from the fitted acceleration g (sin - mu_eff cos) over 0.2-0.8 s.
Then the creep floor that `lsan_mj.twin.creep` reports for the built-in twin scenarios.

    python scripts/creep_study.py
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from test_contact_physics import G, _incline, _run  # noqa: E402

from lsan_mj import scenario as sc  # noqa: E402
from lsan_mj.twin.creep import creep_floor  # noqa: E402


def creep(mu, tan, contact, y):
    m, d, downhill, start, _ = _incline("box", mu, tan, contact=contact, y=y)
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    _run(m, d, 0.5, start, downhill, adr)
    p0 = d.qpos[adr : adr + 3].copy()
    _run(m, d, 2.0, start, downhill, adr)
    return float(np.dot(d.qpos[adr : adr + 3] - p0, downhill)) / 2.0


def mu_eff(mu, tan, contact):
    m, d, downhill, start, theta = _incline("box", mu, tan, contact=contact)
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    t0 = d.time
    t, s = _run(m, d, 0.8, start, downhill, adr)
    late = t - t0 > 0.2
    acc = 2 * np.polyfit(t[late] - t0, s[late], 2)[0]
    return (np.sin(theta) - acc / G) / np.cos(theta)


def main() -> None:
    for contact in sc.CONTACT_MODES:
        print(f"[twin] contact = {contact!r}: {sc.CONTACT_MODES[contact]}")
        for mu, tan in [(0.02, 0.01), (0.05, 0.04), (0.5, 0.25), (0.3, 0.28), (0.3, 0.29)]:
            seam, plate = creep(mu, tan, contact, 2.0), creep(mu, tan, contact, 1.0)
            print(f"  creep  mu {mu:<5} tan {tan:<5} on the seam {seam * 1e3:8.4f} mm/s, "
                  f"on the plate {plate * 1e3:8.4f} mm/s")
        for mu, tan in [(0.3, 0.5), (0.1, 0.4), (0.3, 0.32), (0.02, 0.04), (0.5, 0.6)]:
            e = mu_eff(mu, tan, contact)
            print(f"  slide  mu {mu:<5} tan {tan:<5} mu_eff {e:.4f} ({(e / mu - 1) * 100:+.2f} %)")
    for name in ("paper_s56_twin", "paper_s56_cm_twin", "prototype_t"):
        s = sc.load(name)
        for contact in sc.CONTACT_MODES:
            t = s.with_contact(contact)
            f = creep_floor(t)
            print(f"  creep floor {name} ({s.objects.shape}, mu {s.objects.friction}, "
                  f"g {s.gravity}) {contact}: {f * 1e3:.4f} mm/s")


if __name__ == "__main__":
    main()
