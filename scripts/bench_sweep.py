"""Benchmarks of issue 7: the friction mode's cost against the default contact settings,
and the break-away sweep's simulations per second at 1 and 2 `mujoco.batch` threads.
Ratios from one run (the machine is shared and noisy).

    python scripts/bench_sweep.py
"""

from __future__ import annotations

import time

from lsan_mj import scenario as sc
from lsan_mj import twin


def _with_contact(s: sc.Scenario, contact: str) -> sc.Scenario:
    fields = {**s.twin.__dict__, "contact": contact, **sc.CONTACT_MODES[contact]}
    return s.replace(twin=sc.TwinConfig(**fields))


def friction_mode_cost() -> None:
    print("friction mode against default, closed-loop twin run (one thread):")
    for name, duration in (("prototype_t", 20.0), ("paper_s56_cm_twin", 5.0)):
        base = sc.load(name).replace(duration=duration)
        walls = {}
        for contact in ("default", "friction"):
            s = _with_contact(base, contact)
            twin.run(s.replace(duration=s.controller.period * 2))  # warm caches, creep floor
            t0 = time.perf_counter()
            twin.run(s)
            walls[contact] = time.perf_counter() - t0
        d, f = walls["default"], walls["friction"]
        print(f"  {name:<18} {duration:5.1f} s simulated: default {d:.2f} s, "
              f"friction {f:.2f} s wall -> {f / d:.2f} x")


def main() -> None:
    friction_mode_cost()


if __name__ == "__main__":
    main()
