"""One inside test: an object exactly on the reference cell's edge gets the same answer from
the layout, the arrival bookkeeping, the analytic engine, the twin and the plots."""

import numpy as np

from lsan_mj import analytic, controllers, plots, twin
from lsan_mj.layout import Layout
from lsan_mj.metrics import ArrivalTracker
from lsan_mj.scenario import parse
from lsan_mj.trajectory import Trajectory

# S(3,3) of 2 m cells, reference C[2,2] = (1, 1): x in [2, 4), y in [2, 4) (half-open,
# `Layout.in_cell`). Points on its four edges and two corners, all away from the walls.
POINTS = np.array([[2.0, 3.0], [4.0, 3.0], [3.0, 2.0], [3.0, 4.0], [2.0, 2.0], [4.0, 4.0],
                   [2.0, 4.0], [3.0, 3.0]])
INSIDE = [True, False, True, False, True, False, False, True]
REFERENCE = (1, 1)
SCENARIO = f"""
[surface]
columns = 3
rows = 3
stroke = 0.1
[reference]
cell = [2, 2]
[objects]
positions = {POINTS.tolist()}
shape = "sphere"
size = 0.05
"""


def test_the_layout_decides_half_open_and_closes_the_outer_margins():
    lay = Layout.grid(3, 3)
    assert lay.in_cell(POINTS, REFERENCE).tolist() == INSIDE
    # The east and north margins belong to the last cells (no neighbour claims them).
    assert lay.in_cell(np.array([[6.0, 6.0], [6.0, 1.0]]), (2, 2)).tolist() == [True, False]
    assert lay.in_cell(np.array([[6.0, 1.0]]), (2, 0)).tolist() == [True]


def test_an_object_on_the_edge_gets_one_answer_everywhere():
    lay = Layout.grid(3, 3, stroke=0.1)
    tracker = ArrivalTracker(lay, REFERENCE, (1, len(POINTS)))
    assert tracker.is_inside(POINTS).tolist() == INSIDE

    # The analytic engine: objects at rest on a level surface stay where they are.
    class Level:
        def __call__(self, positions):
            return controllers.Command(None, None, np.zeros((positions.shape[0], 4, 4)))

    out = analytic.simulate(lay, Level(), POINTS[None], reference=REFERENCE, duration=0.5,
                            period=0.05, gravity=9.81, viscous_friction=0.1)
    np.testing.assert_array_equal(out.final_positions[0], POINTS)
    arrivals = out.arrivals.summary(0)["arrival_times"]
    assert [a is not None for a in arrivals] == INSIDE
    assert all(a == 0.0 for a in arrivals if a is not None)

    # The twin: its task's reward counts the same objects inside.
    sc = parse(SCENARIO)
    env = twin.make_environment(sc)
    env.reset()
    task = env.task
    xy = task.object_xyz(env.physics)[:, :2]
    np.testing.assert_array_equal(xy, POINTS)  # no start shift: the walls are far
    assert task.inside_reference(xy).tolist() == INSIDE
    assert task.get_reward(env.physics) == sum(INSIDE) / len(INSIDE)

    # The plots: an object that sits on the edge is outside for the whole run or never.
    time = np.arange(3.0)
    for p, inside in zip(POINTS, INSIDE, strict=True):
        pos = np.broadcast_to(p, (3, 1, 2))
        grid = np.zeros((3, 4, 4))
        traj = Trajectory(time, pos, pos * 0, pos, grid, grid)
        assert plots.active_time(traj, lay, REFERENCE) == (0.0 if inside else 2.0)


def test_observe_steps_equals_observe_at_each_step():
    # The twin's closed loop hands a control step's physics steps to observe_steps at
    # once: the same arrivals and first_all_inside as one observe per step, for objects
    # that enter, leave, re-enter, sit on the edges and leave play (NaN), in a batch.
    lay = Layout.grid(3, 3, cell_size=(1.0, 1.0))
    rng = np.random.default_rng(0)
    k, b, n = 60, 3, 4
    walk = np.cumsum(rng.normal(0.0, 0.2, (k, b, n, 2)), axis=0) + 1.5  # around C[2,2]
    walk[10, 0, 1] = [1.0, 2.0]  # on the cell's own edges: inside
    walk[11, 0, 1] = [2.0, 1.0]  # on the neighbours' edges: outside
    walk[20:30, 1, 2] = np.nan
    walk[40:, 2] = 1.5  # all inside from step 40 on
    times = 0.01 * np.arange(1, k + 1)
    one, many = (ArrivalTracker(lay, (1, 1), (b, n)) for _ in range(2))
    for t, p in zip(times, walk, strict=True):
        one.observe(t, p)
    for lo, hi in ((0, 7), (7, 8), (8, 45), (45, 45), (45, k)):  # blocks of any size
        many.observe_steps(times[lo:hi], walk[lo:hi])
    np.testing.assert_array_equal(many.inside, one.inside)
    np.testing.assert_array_equal(many.last_entry, one.last_entry)
    np.testing.assert_array_equal(many.first_all_inside, one.first_all_inside)
    assert np.isfinite(one.first_all_inside[2]) and one.inside[2].all()


def test_in_cell_is_cell_of():
    # in_cell has its own arithmetic (fewer passes); it must answer as cell_of does, on
    # edges, margins, holes, far off and non-finite points.
    lay = Layout.from_text("###\n#.#", cell_size=(2.0, 0.5))
    rng = np.random.default_rng(1)
    xy = np.concatenate([rng.uniform(-1.5, 7.5, (500, 2)),
                         rng.integers(-1, 8, (200, 2)) * np.array([1.0, 0.25]),
                         [[6.0, 1.0], [np.nan, 0.2], [np.inf, 0.2], [-np.inf, 0.2], [1e300, 0.2],
                          [-1e300, 0.2], [-0.0, 0.0], [-2.0, 0.7]]])
    for cell in [(i, j) for i in range(-1, 4) for j in range(-1, 3)]:
        np.testing.assert_array_equal(lay.in_cell(xy, cell),
                                      (lay.cell_of(xy) == cell).all(-1), str(cell))
    assert not lay.in_cell(xy, (1, 0)).any() and lay.in_cell(xy, (1, 1)).any()  # (1, 0): a hole
