"""What every plot module shares: the headless backend and saving a figure as a PNG."""
import os

import matplotlib
matplotlib.use('Agg')   # headless: runs without a display, in CI too
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, out_dir, name, dpi=110):
    """Lay out, write `out_dir/name` and close the figure; returns the path."""
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path
