"""The compiled equations' written-out products (vessel_sim/models/products.py) against numpy's:
equal to rounding on random inputs (on this project's x86-64 OpenBLAS, bit for bit: that is
what kept the trajectories unchanged, but it depends on the BLAS build), exact on inputs whose
products and sums are exact, and an exact zero is +0.0 as from BLAS."""
import numba
import numpy as np
import pytest

from vessel_sim.models.products import dot3, kinematics, lag_update, mat3_vec, mat3t_vec, \
    mat4_vec
from vessel_sim.models.equations import euler_rate_matrix, rotation_ned_from_body


@numba.njit
def products(a3, b3, A3, A4, v4):
    out = np.empty(11)
    out[0] = dot3(a3[0], a3[1], a3[2], b3[0], b3[1], b3[2])
    out[1:4] = np.array(mat3_vec(A3, b3[0], b3[1], b3[2]))
    out[4:7] = np.array(mat3t_vec(A3, b3[0], b3[1], b3[2]))
    out[7:11] = mat4_vec(A4, v4[0], v4[1], v4[2], v4[3])
    return out


def reference(a3, b3, A3, A4, v4):
    return np.concatenate(([a3 @ b3], A3 @ b3, A3.T @ b3, A4 @ v4))


def magnitude(a3, b3, A3, A4, v4):
    """Sum of |terms| of each result: the scale of its rounding error."""
    return np.concatenate(([np.abs(a3) @ np.abs(b3)], np.abs(A3) @ np.abs(b3),
                           np.abs(A3).T @ np.abs(b3), np.abs(A4) @ np.abs(v4)))


def test_random_inputs_give_numpys_products_to_rounding():
    rng = np.random.default_rng(1)
    for _ in range(2000):
        scale = np.exp(rng.uniform(-5, 5, 5))
        args = (rng.standard_normal(3) * scale[0], rng.standard_normal(3) * scale[1],
                rng.standard_normal((3, 3)) * scale[2], rng.standard_normal((4, 4)) * scale[3],
                rng.standard_normal(4) * scale[4])
        err = np.abs(products(*args) - reference(*args))
        assert np.all(err <= 4 * np.finfo(float).eps * magnitude(*args))


def test_exact_inputs_give_exact_results_and_zero_is_positive():
    rng = np.random.default_rng(2)
    for _ in range(500):
        args = (rng.integers(-9, 10, 3) * 1.0, rng.integers(-9, 10, 3) * 1.0,
                rng.integers(-9, 10, (3, 3)) * 1.0, rng.integers(-9, 10, (4, 4)) * 1.0,
                rng.integers(-9, 10, 4) * 1.0)
        assert products(*args).tolist() == reference(*args).tolist()
    zeros = products(np.array([-1.0, 2.0, -3.0]), np.array([0.0, -0.0, 0.0]),
                     -np.eye(3), -np.eye(4), np.array([0.0, -0.0, 0.0, -0.0]))
    assert np.all(zeros == 0.0) and not np.any(np.signbit(zeros))


@pytest.mark.parametrize('eta', [[1.0, 2.0, 3.0, 0.1, -0.2, 2.5], [0.0] * 6,
                                 [5.0, -1.0, 0.0, -0.7, 0.6, 6.0]])
def test_kinematics_are_the_rotation_and_euler_rate_products(eta):
    eta = np.array(eta)
    nu = np.array([1.5, -0.3, 0.2, 0.05, -0.02, 0.1])
    expected = np.concatenate((rotation_ned_from_body(*eta[3:6]) @ nu[0:3],
                               euler_rate_matrix(eta[3], eta[4]) @ nu[3:6]))
    assert kinematics(eta, nu) == pytest.approx(expected, rel=1e-15, abs=1e-15)


def test_lag_update_is_the_discretised_step():
    rng = np.random.default_rng(3)
    for _ in range(200):
        ad, bd = rng.standard_normal((2, 2)), rng.standard_normal((2, 1))
        x, u, u_prev = rng.standard_normal((2, 3)), rng.standard_normal(3), rng.standard_normal(3)
        expected = ad @ x + bd * (0.5 * (u + u_prev))
        assert lag_update(ad, bd, x, u, u_prev) == pytest.approx(expected, rel=1e-14, abs=1e-14)
