"""The paper's control laws: their definitions, bounds and batch behaviour."""

import numpy as np
import pytest

from lsan_mj import controllers, kinematics
from lsan_mj.layout import Layout
from lsan_mj.scenario import random_positions

MULTI = [controllers.Funnel, controllers.Distributed, controllers.Wave]


@pytest.mark.parametrize("law", MULTI)
@pytest.mark.parametrize("text", ["#####\n#####\n#####\n#####", "###\n.#.", "#..\n###\n..#"])
def test_heights_stay_in_the_stroke_and_cells_stay_flat(law, text):
    lay = Layout.from_text(text, stroke=0.8)
    rng = np.random.default_rng(0)
    for ref in map(tuple, lay.cells):
        for a in (0.0, 0.3, 1.0):
            ctl = law(layout=lay, reference=ref, a=a, b=1 - a)
            pos = np.stack([random_positions(lay, rng.integers(1, 12), rng) for _ in range(1)])
            h = ctl(pos).heights
            lay.check_heights(h)  # raises outside [0, l]
            np.testing.assert_allclose(kinematics.planarity_residual(h)[:, lay.mask], 0.0,
                                       atol=1e-12)
            i, j = ref
            np.testing.assert_allclose(h[:, i:i + 2, j:j + 2], 0.0, atol=1e-12)


def _cells(*ij, size=2.0):
    """Objects at the centres of the given cells, (1, N, 2)."""
    return (np.array(ij, float)[None] + 0.5) * size


def test_wave_tilts_only_the_outermost_occupied_column_and_row():
    lay = Layout.grid(5, 4)
    ctl = controllers.Wave(layout=lay, reference=(2, 0), a=0.4, b=0.6)
    cmd = ctl(_cells((0, 1), (1, 3), (3, 2), (2, 0)))
    np.testing.assert_allclose(cmd.dz1, [[0.4, 0, 0, -0.4, 0]])
    np.testing.assert_allclose(cmd.dz2, [[0, 0, 0, -0.6]])


def test_distributed_spreads_over_occupied_columns_and_rows():
    lay = Layout.grid(5, 4)
    ctl = controllers.Distributed(layout=lay, reference=(2, 0), a=0.4, b=0.6)
    cmd = ctl(_cells((0, 1), (1, 3), (4, 3), (4, 1)))
    np.testing.assert_allclose(cmd.dz1, [[0.2, 0.2, 0, 0, -0.4]])
    np.testing.assert_allclose(cmd.dz2, [[0, -0.3, 0, -0.3]])


def test_funnel_ignores_the_objects():
    lay = Layout.grid(5, 4)
    ctl = controllers.Funnel(layout=lay, reference=(2, 0), a=0.5, b=0.5)
    cmd = ctl(_cells((0, 1)))
    np.testing.assert_allclose(cmd.dz1, [[0.25, 0.25, 0, -0.25, -0.25]])
    np.testing.assert_allclose(cmd.dz2, [[0, -0.5 / 3, -0.5 / 3, -0.5 / 3]])


def test_with_every_object_home_the_surface_is_level():
    lay = Layout.grid(5, 4)
    for law in (controllers.Distributed, controllers.Wave):
        cmd = law(layout=lay, reference=(2, 0))(_cells((2, 0), (2, 0)))
        np.testing.assert_allclose(cmd.heights, 0.0)


@pytest.mark.parametrize("law", MULTI)
def test_a_batch_is_the_stack_of_its_members(law):
    lay = Layout.grid(4, 5)
    rng = np.random.default_rng(5)
    pos = np.stack([random_positions(lay, 7, rng) for _ in range(6)])
    ctl = law(layout=lay, reference=(1, 3), a=0.7, b=0.3)
    batch = ctl(pos).heights
    for b in range(6):
        np.testing.assert_array_equal(batch[b], ctl(pos[b:b + 1]).heights[0])


def test_single_cell_pushes_towards_the_target_and_saturates():
    lay = Layout.grid(1, 1)
    ctl = controllers.SingleCell.from_layout(lay)
    cmd = ctl(np.array([[[1.5, 0.2]], [[0.0, 2.0]]]))  # east-south of centre; far corner
    # East of target: DZ1 < 0 (east side higher) pushes west; south: DZ2 < 0 pushes north.
    assert cmd.dz1[0, 0] < 0 and cmd.dz2[0, 0] > 0
    assert np.abs(cmd.dz1).max() <= 0.5 + 1e-12 and np.abs(cmd.dz2).max() <= 0.5 + 1e-12
    lay.check_heights(cmd.heights)


def test_bad_split_is_refused():
    with pytest.raises(ValueError, match="a \\+ b = 1"):
        controllers.Wave(layout=Layout.grid(2, 2), reference=(0, 0), a=0.5, b=0.6)


@pytest.mark.parametrize("name", sorted(controllers.LAWS))
def test_every_law_is_a_controller_with_the_protocols_shapes(name):
    from lsan_mj.scenario import parse

    surface = "columns = 1\nrows = 1" if name == "single-cell" else "columns = 4\nrows = 3"
    count = 1 if name == "single-cell" else 5
    sc = parse(f'[surface]\n{surface}\n[reference]\ncell = [1, 1]\n[controller]\nname = '
               f'"{name}"\n[objects]\ncount = {count}\n')
    law = controllers.make(sc)
    assert isinstance(law, controllers.Controller)
    n, m = sc.layout.n, sc.layout.m
    pos = np.stack([sc.objects.positions, sc.objects.positions[::-1]])  # a batch of 2
    cmd = law(pos)
    assert isinstance(cmd, controllers.Command)
    if name == "path":  # per-cell drops: on a mask a column has no single drop
        assert cmd.dz1.shape == cmd.dz2.shape == (2, n, m)
    else:
        assert cmd.dz1.shape == (2, n) and cmd.dz2.shape == (2, m)
    assert cmd.heights.shape == (2, n + 1, m + 1)
    assert isinstance(getattr(law, "cell_based", False), bool)


def _columns_rows_by_the_formula(law, positions):
    """The objects' columns and rows written out plainly: ``floor(x / W)`` clipped to the
    grid, objects out of play (not finite) in the reference cell."""
    lay = law.layout
    live = np.isfinite(positions).all(-1)
    p = np.where(live[..., None], positions, 0.0)
    i = np.clip((p[..., 0] // lay.width).astype(int), 0, lay.n - 1)
    j = np.clip((p[..., 1] // lay.length).astype(int), 0, lay.m - 1)
    return np.where(live, i, law.reference[0]), np.where(live, j, law.reference[1])


@pytest.mark.parametrize("text, cell, ref", [
    ("#####\n#####\n#####", (0.3, 0.7), (1, 2)),  # cells whose division rounds
    ("###\n#.#\n###", (2.0, 2.0), (0, 0)),  # a hole
    ("#", (0.25, 0.25), (0, 0)),
    ("######", (0.3, 0.3), (5, 0)),  # one row: no column above the reference
])
def test_the_wave_tables_give_the_general_path_bit_for_bit(text, cell, ref):
    """`Wave.surface` (its per-layout tables) against `MultiCellLaw.surface` (the drops,
    then `kinematics.length_update`), and `columns_rows` against the plain formula, on
    random positions with objects out of play, on cell edges and on the outer margins."""
    from lsan_mj.controllers.command import MultiCellLaw

    lay = Layout.from_text(text, cell_size=cell, stroke=0.1)
    rng = np.random.default_rng(3)
    extent = np.array([lay.n * cell[0], lay.m * cell[1]])
    x = np.stack([random_positions(lay, 9, rng) for _ in range(40)])
    x[:5, :3] = np.round(x[:5, :3] / cell) * cell  # on the grid lines
    x[5, :2] = extent  # the north-east corner
    x[6:9, 4] = np.nan  # out of play
    for a in (0.5, 1.0, 0.3):
        law = controllers.Wave(layout=lay, reference=ref, a=a, b=1 - a)
        fast, general = law.surface(x), MultiCellLaw.surface(law, x)
        for u, v in zip(fast, general, strict=True):
            assert u.shape == v.shape and u.tobytes() == v.tobytes()  # every bit
        for u, v in zip(law.columns_rows(x), _columns_rows_by_the_formula(law, x),
                        strict=True):
            np.testing.assert_array_equal(u, v)


@pytest.mark.parametrize("cell", [(0.3, 0.7), (2.0, 2.0), (0.1, 1 / 3)])
def test_cells_are_the_floor_division_on_every_edge_float(cell):
    """`cells` and `cells_by_object` on one run's few objects (numpy's floor division) and
    on a batch past `FLOOR_DIVIDE_BELOW` (the rounded quotient, corrected at each cell's
    first float): ``clip(p // size, 0, top)`` at every cell edge as the engines compute
    it (``k size``) and two floats either side, the margins and beyond them."""
    from lsan_mj.controllers.command import FLOOR_DIVIDE_BELOW

    lay = Layout.from_text("#####\n#####\n#####\n#####", cell_size=cell, stroke=0.1)
    law = controllers.Wave(layout=lay, reference=(1, 2))
    edges = [np.arange(-1, k + 2) * s for k, s in ((lay.n, cell[0]), (lay.m, cell[1]))]
    near = [np.concatenate([np.nextafter(e, d * np.inf) if d else e for d in (-1, 0, 1)]
                           + [np.nextafter(np.nextafter(e, d * np.inf), d * np.inf)
                              for d in (-1, 1)]) for e in edges]
    count = max(len(near[0]), len(near[1]))
    x = np.stack([np.resize(near[0], count), np.resize(near[1][::-1], count)], -1)
    for runs in (1, FLOOR_DIVIDE_BELOW // count + 1):
        pos = np.broadcast_to(x, (runs, count, 2)).copy()
        expect = np.stack([np.clip((pos[..., a] // cell[a]).astype(int), 0, k - 1)
                           for a, k in enumerate((lay.n, lay.m))], 1)  # (B, 2, N)
        np.testing.assert_array_equal(law.cells(pos), expect)
        np.testing.assert_array_equal(law.cells_by_object(pos), expect.transpose(2, 1, 0))
