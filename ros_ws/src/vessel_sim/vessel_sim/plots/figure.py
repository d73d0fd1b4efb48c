"""What every plot module shares: a new figure and saving it as a PNG.

Figures are matplotlib `Figure` objects drawn by the Agg renderer when saved, not pyplot's: no
backend is chosen and no window or global figure list is touched, so plotting runs without a
display (in CI too) and importing this module changes nothing in the process.
"""
import os

from matplotlib.figure import Figure


def subplots(*grid, figsize, **options):
    """(figure, axes) as pyplot.subplots gives them: `grid` rows and columns (default one)."""
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(*grid, **options)


def save(fig, out_dir, name, dpi=110):
    """Lay out and write `out_dir/name`; returns the path."""
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    return path
