"""Figures computed the same way from the sources' equations (validation/sources.py) and from the
models (validation/extractors.py): the natural frequency and slowest root of a set of roots, the
exponent of a power law. No ROS.
"""
import math

import numpy as np


def natural_frequency(roots):
    """sqrt of the product of the two slowest roots (a pair's natural frequency)."""
    pair = roots[np.argsort(np.abs(roots))[:2]]
    return float(math.sqrt(abs(np.real(pair[0] * pair[1]))))


def slowest_root(roots):
    """Real part of the slowest root [1/s]."""
    return float(np.real(roots[np.argmin(np.abs(roots))]))


def thrust_exponent(table):
    """n of thrust ~ voltage^n, least squares on the logarithms."""
    v = np.log(np.array(sorted(table)))
    t = np.log(np.array([table[k] for k in sorted(table)]))
    return float(np.polyfit(v, t, 1)[0])
