"""The environment's equations that the models' compiled code calls too: the current at an
instant and the wave sum at points. Plain Python (numpy, math), no imports of the package:
models/jit.py registers them for numba (and compiles `sample_points` for WaveField), and
environment/world.py and waves.py use them, so each exists once.
"""
import math

import numpy as np


def current_ned_at(t, terms):
    """The current [m/s, NED] at time t from Environment.current_terms = (speed, amplitude,
    period, phase, cos(direction), sin(direction)): horizontal, its speed varying as
    speed + amplitude sin(2 pi t / period + phase). Plain Python, also compiled."""
    speed, amplitude, period, phase, cos_dir, sin_dir = terms
    if amplitude > 0.0:
        speed += amplitude * math.sin(2.0 * math.pi * t / period + phase)
    return np.array((speed * cos_dir, speed * sin_dir, 0.0))


def sample_points(t, north, east, depth, velocity, amplitude, omega, phase, wavenumber,
                  velocity_amplitude, cos_dir, sin_dir):
    """Elevation eta [m, up] and (if `velocity`) the NED orbital velocity [m/s] at points given
    as 1-D arrays (depth below the calm surface, held at 0 above it): eta = sum a_j cos(chi_j),
    horizontal velocity sum a_j w_j e^(-k_j d) cos(chi_j) along the travel direction, upward
    sum a_j w_j e^(-k_j d) sin(chi_j), chi_j = k_j x - w_j t + phase_j, x the distance along
    the travel direction. Plain Python, compiled (models/jit.py: wave_points)."""
    n = north.shape[0]
    eta = np.zeros(n)
    vel = np.zeros((n, 3))
    for i in range(n):
        along = north[i] * cos_dir + east[i] * sin_dir
        d = max(depth[i], 0.0)
        elevation, horizontal, up = 0.0, 0.0, 0.0
        for j in range(amplitude.shape[0]):
            chi = wavenumber[j] * along - (omega[j] * t - phase[j])
            c = math.cos(chi)
            elevation += amplitude[j] * c
            if velocity:
                decay = math.exp(-wavenumber[j] * d) * velocity_amplitude[j]
                horizontal += decay * c
                up += decay * math.sin(chi)
        eta[i] = elevation
        vel[i, 0] = horizontal * cos_dir
        vel[i, 1] = horizontal * sin_dir
        vel[i, 2] = -up
    return eta, vel
