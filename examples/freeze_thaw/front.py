"""The freezing front of a particle output: the outer edge of S_c >= 1/2, row by row (shared by
plot_front.py and where_needed_five_cycles.py)."""
import numpy as np


def front_distance(x, s_c, row):
    """Distance from the source (x = 0) of the freezing front along the points of @p row (a
    boolean mask): where S_c falls through 1/2 beyond the outermost frozen point, interpolated
    between it and the next point; 0 if no point of the row is frozen. Once the thaw starts at the
    source the frozen zone detaches from it, so the front is the outer edge, not the first crossing.
    """
    order = np.argsort(x[row, 0])
    xs, ss = x[row, 0][order], s_c[row][order]
    frozen = np.nonzero(ss >= 0.5)[0]
    if frozen.size == 0:
        return 0.0
    i = frozen[-1]
    if i + 1 == xs.size:
        return xs[-1]
    return xs[i] + (ss[i] - 0.5) * (xs[i + 1] - xs[i]) / (ss[i] - ss[i + 1])


def row_fronts(x, fields):
    """The rows by the points' initial height (x - u: the soil moves as it heaves) and the front of
    each, for the positions @p x and fields @p fields of vtu.read_particles()."""
    s_c = 1.0 - fields["Sl"]
    y0 = np.round(x[:, 1] - fields["u"][:, 1], 3)  # float32 positions
    rows = np.unique(y0)
    return rows, np.array([front_distance(x, s_c, y0 == r) for r in rows])
