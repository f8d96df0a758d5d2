"""The MuJoCo model of a surface: actuators, hinged panels, seams, objects and walls.

Built with `mujoco.MjSpec` only (no XML text is composed here); `to_xml` writes the files
in ``models/``. Element names (stable, used by `lsan_mj.twin` and the tests; 0-based
indices as in `lsan_mj.layout`):

* ``tip_{ia}_{ja}`` body, ``slide_{ia}_{ja}`` vertical slide joint (range ``[0, l]``) and
  ``act_{ia}_{ja}`` position actuator of actuator ``(ia, ja)``;
* ``cell_{i}_{j}`` panel body of cell ``(i, j)``, a child of its SW actuator tip through
  hinges ``pitch_{i}_{j}`` (about y) and ``roll_{i}_{j}`` (about the rotated x), so the
  panel's rotation is ``R = Ry(theta) Rx(phi)`` (eq. ``rotation_matrix_euler``);
* ``shoe_{i}_{j}_{c}`` (``c`` = 1 SE, 2 NE, 3 NW) a small body on the panel with two slide
  joints ``shoe_{i}_{j}_{c}_x``/``_y`` in the panel plane, tied to the corner's actuator
  tip by the ``connect`` equality ``corner_{i}_{j}_{c}``: net one point-on-plane
  constraint per corner, so the model has ``actuators - cells`` DOF (`Layout.dof`) and a
  command that breaks planarity (eq. ``4-1``) shows up as equality residuals (efc) and
  actuator forces; with ``corners="rod"`` no shoes: each corner is the spatial tendon
  ``corner_{i}_{j}_{c}`` from site ``tip_{ia}_{ja}`` to site ``corner_{i}_{j}_{c}`` on the
  panel (`corner_rod` below its level corner) held at its length by the tendon equality
  ``corner_{i}_{j}_{c}`` (one row), the plates all on the panel;
* ``obj_{k}`` object body with free joint ``obj_{k}`` (translation, damped by the paper's
  viscous friction), ``obj_{k}_shell`` its shape on an undamped ball joint ``obj_{k}_spin``
  at the centre of mass, geom ``obj_{k}``;
* ``wall_{w}`` walls along every boundary edge of the mask (outer margins and holes).

With ``[twin] surface = "kinematic"`` every cell is one mocap body ``cell_{i}_{j}`` holding
its plates (geoms ``cell_*``, ``shoe_*``), posed each step from the tips, whose slides and
servos are integrated in numpy, their state in ``userdata`` (`lsan_mj.twin.model.kinematic`);
with ``visual`` each tip is a mocap body ``tip_{ia}_{ja}`` holding its rod: no actuators,
slides, hinges, shoe bodies or equalities.

With ``open_chain=True`` each panel instead rides on its own vertical slide
``oc_z_{i}_{j}`` and hinges ``pitch_{i}_{j}``/``roll_{i}_{j}``, driven directly by
actuators ``oc_z_{i}_{j}``, ``oc_pitch_{i}_{j}``, ``oc_roll_{i}_{j}`` (no shared tips, no
equalities); the benchmark uses it to price the panel mechanism.

Design notes, every number with its source: ``docs/seams.md`` and ``models/README.md``.
"""

from __future__ import annotations

import mujoco
import numpy as np

from lsan_mj.scenario import Scenario
from lsan_mj.twin.model.kinematic import _kinematic_panels, is_kinematic
from lsan_mj.twin.model.objects import _objects
from lsan_mj.twin.model.params import (
    CORNER_DESIGNS,
    DEFAULT_CORNERS,
    DEFAULT_SEAM,
    OBJECT_RGBA,
    bevel_chamfer,
    object_geometry,
    panel_params,
    start_positions,
)
from lsan_mj.twin.model.surface import _actuated_panels, _bevel_plate_vertices, _open_chain_panels
from lsan_mj.twin.model.walls import _walls
from lsan_mj.twin.names import name as _name


def _defaults(spec: mujoco.MjSpec) -> None:
    main = spec.default
    main.geom.contype = 0
    main.geom.conaffinity = 0
    visual = spec.add_default("visual", main)
    visual.geom.contype = 0
    visual.geom.conaffinity = 0
    visual.geom.group = 2
    visual.geom.density = 0.0
    collision = spec.add_default("collision", main)
    collision.geom.group = 3
    # Bit 0: objects collide with panels, walls and each other; panels and walls never
    # collide with each other (contype 0).
    collision.geom.contype = 0
    collision.geom.conaffinity = 1
    collision.geom.density = 0.0
    obj = spec.add_default("object", collision)
    obj.geom.contype = 1
    obj.geom.conaffinity = 1
    obj.geom.group = 1  # shown by default
    obj.geom.condim = 3  # sliding friction only: no torsional or rolling resistance
    # priority 1 > panels' 0: the object's friction/solref/condim define the pair
    # (MuJoCo docs, "Contact parameters": the higher priority geom wins, no mixing).
    obj.geom.priority = 1
    wall = spec.add_default("wall", collision)
    wall.geom.priority = 2  # walls' own (frictionless, elastic) parameters win
    wall.geom.condim = 1
    wall.geom.friction = [0.0, 0.0, 0.0]
    panel = spec.add_default("panel", collision)
    panel.geom.friction = [0.0, 0.0, 0.0]  # irrelevant: objects have priority


def build_spec(scenario: Scenario, *, open_chain: bool = False, seam: str = DEFAULT_SEAM,
               corners: str = DEFAULT_CORNERS, with_objects: bool = True,
               visual: bool = True) -> mujoco.MjSpec:
    """The model of a scenario as an `mujoco.MjSpec` (see the module docstring for names).

    Args:
      scenario: the run description; its layout, actuators, objects, gravity and twin
        settings are used.
      open_chain: build each panel on its own slide and two hinges, driven directly.
      seam: panel plate design, ``"corner"`` (the default, `DEFAULT_SEAM`), ``"overlap"``,
        ``"bevel"`` or ``"exact"`` (`panel_params`, docs/seams.md).
      corners: how the panels' corners are tied to the tips, ``"shoe"`` (the default,
        `DEFAULT_CORNERS`) or ``"rod"`` (`CORNER_DESIGNS`; the mechanism only).
      with_objects: add the scenario's objects (False: the bare surface, for checks).
      visual: False leaves out the kinematic surface's visual plates and its tips' rods
        (the twin's own model, which nothing renders; the mechanism keeps them).
    """
    if corners not in CORNER_DESIGNS:
        raise ValueError(f"corners must be one of {CORNER_DESIGNS}, got {corners!r}")
    layout, twin, objects = scenario.layout, scenario.twin, scenario.objects
    if twin.sleep and corners == "rod":
        # MuJoCo's sleep does not support tendon equalities (engine_sleep.c).
        raise ValueError("corners='rod' cannot sleep ([twin] sleep = true): its corners "
                         "are tendon equalities; use corners='shoe'")
    w, l_ = layout.cell_size
    stroke = layout.stroke
    dt = twin.timestep
    spec = mujoco.MjSpec()
    spec.modelname = f"lsan_{scenario.name}"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    opt = spec.option
    opt.timestep = dt
    opt.gravity = [0.0, 0.0, -scenario.gravity]
    # implicitfast: the slide and object damping are integrated implicitly (stable at
    # any damping); MuJoCo docs, "Numerical integration".
    opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    # CG instead of MuJoCo's default Newton: the constraint solve is 93 % of mj_step and
    # Newton's Hessian factorization grows faster with the cells. One run of
    # scripts/bench_twin.py (README, Benchmarks): 1.9x faster closed loop on S(5,6) (60 s
    # of the wave law, 14.0 s against 26.1 s wall), step time ~ cells^1.14 against
    # Newton's ^1.70. Same tolerance; on the chaotic S(5,6) the two solvers' trajectories
    # part (wave converged_at 15.6 s CG, 19.9 s Newton, in that run).
    opt.solver = mujoco.mjtSolver.mjSOL_CG
    opt.cone = (mujoco.mjtCone.mjCONE_ELLIPTIC if twin.cone == "elliptic"
                else mujoco.mjtCone.mjCONE_PYRAMIDAL)
    opt.impratio = twin.impratio
    opt.noslip_iterations = twin.noslip_iterations
    spec.stat.extent = float(max(layout.extent))
    spec.stat.center = [layout.extent[0] / 2, layout.extent[1] / 2, stroke / 2]
    _defaults(spec)
    spec.add_material(name="panel", rgba=[0.85, 0.85, 0.8, 1.0])
    spec.add_material(name="rod", rgba=[0.3, 0.3, 0.35, 1.0])
    spec.add_material(name="wall", rgba=[0.6, 0.4, 0.3, 0.3])
    spec.add_material(name="object", rgba=list(OBJECT_RGBA))
    world = spec.worldbody
    world.add_light(name="sun", pos=[layout.extent[0] / 2, layout.extent[1] / 2,
                                     3 * max(layout.extent)], dir=[0, 0, -1],
                    type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)

    pp = panel_params(layout, seam=seam)
    if seam == "bevel":
        spec.add_mesh(name="bevel_plate",
                      uservert=_bevel_plate_vertices(pp, *bevel_chamfer(layout)))
    if open_chain:
        _open_chain_panels(spec, scenario, pp)
    elif is_kinematic(scenario):
        _kinematic_panels(spec, scenario, pp, visual=visual)
    else:
        _actuated_panels(spec, scenario, pp, corners=corners)
    _walls(spec, scenario)
    if twin.sleep:
        _allow_sleep(spec, scenario, mechanism=not open_chain and not is_kinematic(scenario))
    # Where the objects start, computed once per model (the home key below holds it, and
    # `lsan_mj.twin.run` reads the shift off that key).
    start = start_positions(scenario)[0] if with_objects else np.zeros((0, 2))
    if with_objects:
        _objects(spec, scenario, start)

    key = spec.add_key(name="home")
    model = spec.compile()
    qpos = model.qpos0.copy()
    rest, _ = object_geometry(objects.shape, objects.size)
    for k, (x, y) in enumerate(start):
        adr = model.jnt_qposadr[model.joint(_name("obj", k)).id]
        qpos[adr : adr + 3] = [x, y, rest]
    key.qpos = qpos.tolist()
    key.ctrl = [0.0] * model.nu
    key.act = [0.0] * model.na
    return spec


def _allow_sleep(spec: mujoco.MjSpec, scenario: Scenario, *, mechanism: bool) -> None:
    """MuJoCo's sleeping islands on (``[twin] sleep``): a tree still within
    ``sleep_tolerance`` (MuJoCo's default 1e-3: 1 mm/s, 1 mrad/s per unit length) for 10
    steps sleeps with its island (MuJoCo docs, "Sleeping islands"). Actuated trees never
    sleep on their own (`mjSLEEP_AUTO_NEVER`: a new ctrl does not wake them); the
    mechanism's tips, each the root of its slide, panel and shoes, are allowed to, and
    the twin wakes them when their command changes (`lsan_mj.twin.environment`)."""
    spec.option.enableflags |= mujoco.mjtEnableBit.mjENBL_SLEEP
    if mechanism:
        for ia, ja in scenario.layout.actuators:
            spec.body(_name("tip", ia, ja)).sleep = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED




def build_model(scenario: Scenario, **kw) -> mujoco.MjModel:
    """Compile `build_spec` (same keyword arguments)."""
    return build_spec(scenario, **kw).compile()


def to_xml(scenario: Scenario, **kw) -> str:
    """The MJCF text of `build_spec` (what ``lsan model`` writes)."""
    return build_spec(scenario, **kw).to_xml()
