"""Layouts: DOF from the rank of the planarity constraints, masks, cells at points."""

import numpy as np
import pytest

from lsan_mj.layout import Layout, LayoutError


@pytest.mark.parametrize("n,m", [(1, 1), (1, 10), (2, 2), (5, 6), (7, 3)])
def test_full_grid_dof_is_n_plus_m_plus_1(n, m):
    lay = Layout.grid(n, m)
    assert len(lay.actuators) == (n + 1) * (m + 1)
    assert lay.dof == n + m + 1  # paper: n + m orientation DOF, plus the common height
    assert len(lay.column_runs) == n and len(lay.row_runs) == m


def test_prototype_t_has_4_cells_on_10_actuators_and_6_dof():
    lay = Layout.prototype()
    assert len(lay.cells) == 4 and len(lay.actuators) == 10
    assert lay.dof == 6
    # 3 column runs + 2 row runs = 5 independent tilts, plus the height offset.
    assert len(lay.column_runs) + len(lay.row_runs) + 1 == lay.dof


def _random_connected_mask(rng, n, m):
    mask = np.zeros((n, m), bool)
    cell = (rng.integers(n), rng.integers(m))
    mask[cell] = True
    for _ in range(rng.integers(1, max(2, n * m))):  # grow a random connected blob
        i, j = np.argwhere(mask)[rng.integers(mask.sum())]
        di, dj = [(1, 0), (-1, 0), (0, 1), (0, -1)][rng.integers(4)]
        if 0 <= i + di < n and 0 <= j + dj < m:
            mask[i + di, j + dj] = True
    return mask


def _component(mask, start):
    """The cells reachable from ``start`` through shared edges (plain BFS, the oracle)."""
    seen, stack = {start}, [start]
    while stack:
        i, j = stack.pop()
        for nb in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            if (0 <= nb[0] < mask.shape[0] and 0 <= nb[1] < mask.shape[1] and mask[nb]
                    and nb not in seen):
                seen.add(nb)
                stack.append(nb)
    out = np.zeros_like(mask)
    out[tuple(np.array(sorted(seen)).T)] = True
    return out


def _random_masks(seed, count):
    """Blobs grown cell by cell, and sparse random grids cut to one component (holes)."""
    rng = np.random.default_rng(seed)
    for k in range(count):
        n, m = rng.integers(1, 9, size=2)
        if k % 2:
            yield _random_connected_mask(rng, n, m)
        else:
            mask = rng.random((n, m)) < rng.uniform(0.4, 0.9)
            mask[rng.integers(n), rng.integers(m)] = True
            yield _component(mask, tuple(np.argwhere(mask)[rng.integers(mask.sum())]))


def test_constraint_rank_equals_the_dense_rank_on_random_masks():
    # Oracle: the rank of the dense constraint matrix (SVD) against the proof's count.
    holes = 0
    for mask in _random_masks(1, 400):
        lay = Layout(mask)
        assert lay.constraint_rank == np.linalg.matrix_rank(lay.constraint_matrix)
        assert lay.dof == len(lay.actuators) - np.linalg.matrix_rank(lay.constraint_matrix)
        runs = len(lay.column_runs) + len(lay.row_runs)
        assert lay.dof <= runs + 1  # every tilt is set by the runs' drops
        holes += runs + 1 > lay.dof  # a hole couples the runs around it
    assert holes > 20  # the sample holds many masks with holes (29 of 400)


def test_connectivity_matches_a_plain_search_on_random_grids():
    rng = np.random.default_rng(2)
    refused = 0
    for _ in range(300):
        mask = rng.random(tuple(rng.integers(1, 9, size=2))) < 0.6
        if not mask.any():
            continue
        connected = _component(mask, tuple(np.argwhere(mask)[0])).sum() == mask.sum()
        if connected:
            Layout(mask)
        else:
            refused += 1
            with pytest.raises(LayoutError, match="not connected"):
                Layout(mask)
    assert 50 < refused < 250


def test_facts_of_s500_without_a_dense_matrix():
    facts = Layout.grid(500, 500).facts(reference=(0, 0))
    assert (facts["cells"], facts["actuators"], facts["dof"]) == (250_000, 251_001, 1001)
    assert len(facts["inputs"]["columns"]) == 500 and len(facts["inputs"]["rows"]) == 500
    assert facts["inputs"]["columns"][4] == {"I": 5, "J": [1, 500], "input": "DZ1 of column 5"}
    assert facts["reference"] == [1, 1]


def test_ring_has_fewer_inputs_than_runs():
    # A hole couples the runs around it: 4 column runs + 4 row runs, but 16 - 8 - 1 = 7 tilts.
    ring = Layout.from_text("###\n#.#\n###")
    assert ring.dof == 8
    assert len(ring.column_runs) + len(ring.row_runs) == 8


def test_text_mask_top_line_is_north():
    lay = Layout.from_text("#..\n###")
    assert lay.mask.shape == (3, 2)
    assert lay.mask[0, 1] and not lay.mask[1, 1] and lay.mask[:, 0].all()
    assert lay.to_text() == "#..\n###"


@pytest.mark.parametrize("text,msg", [
    ("#.\n.#", "not connected"),
    ("..", "no cells"),
    ("#x", "only '#' and '.'"),
])
def test_bad_masks(text, msg):
    with pytest.raises(LayoutError, match=msg):
        Layout.from_text(text)


@pytest.mark.parametrize("kwargs,msg", [
    ({"cell_size": (0.0, 1.0)}, "cell size"), ({"stroke": -1.0}, "stroke"),
])
def test_bad_sizes(kwargs, msg):
    with pytest.raises(LayoutError, match=msg):
        Layout.grid(2, 2, **kwargs)


def test_cell_of_points():
    lay = Layout.from_text("##\n#.", cell_size=(2.0, 1.0))
    xy = np.array([[0.5, 0.5], [3.9, 1.5], [3.0, 0.5], [4.0, 2.0], [-0.1, 0.2], [2.0, 1.0]])
    np.testing.assert_array_equal(
        lay.cell_of(xy), [[0, 0], [1, 1], [-1, -1], [1, 1], [-1, -1], [1, 1]])
    np.testing.assert_array_equal(lay.contains(xy), [True, True, False, True, False, True])


def test_lsan_analyze_s500_with_the_default_run(tmp_path, capsys):
    # A surface too large to run for the default 600 s is still one to analyze.
    import json

    from lsan_mj.cli import main

    toml = tmp_path / "s500.toml"
    toml.write_text("[surface]\ncolumns = 500\nrows = 500\n[reference]\ncell = [1, 1]\n")
    assert main(["analyze", str(toml), "--json"]) == 0
    facts = json.loads(capsys.readouterr().out)
    assert (facts["cells"], facts["dof"], facts["constraints_rank"]) == (250_000, 1001, 250_000)
