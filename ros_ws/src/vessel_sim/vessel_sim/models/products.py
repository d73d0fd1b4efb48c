"""The small matrix-vector and dot products of the compiled equations, written out, and what is
built on them: the 6-DOF kinematics, the ground truth's vectors and the update of the sensors'
second-order lag (numba; those three also have compiled entry points for Python callers).

numba hands a product such as `R @ v` to BLAS (OpenBLAS, as numpy does), about 0.2 us of call and
allocation for a 3-vector, more than the model's arithmetic. Written out with the order of
operations of OpenBLAS 0.3's x86-64 FMA kernels (found by comparing bit for bit with the
kernels numba and numpy called here, on random and zero-laden inputs), they give the results
those gave at a few ns, so the models' trajectories and the recorded bags stayed bit for bit
what they were; on another BLAS build the old products could round differently, these do not
(tests/test_products.py: numpy's products to rounding, exact inputs exactly, zero's sign):
- a 3-vector dot product (ddot) and A.T @ v for a C-ordered 3x3 A (dgemv 'N'): the products
  accumulated by fused multiply-adds in index order;
- A @ v for a C-ordered 3x3 A (dgemv 'T', its 3-column path): fma(a2, v2, fma(a0, v0, a1 v1));
- A @ v for a C-ordered 4x4 A (dgemv 'T', its 4x4 kernel): (a0 v0 + a2 v2) + (a1 v1 + a3 v3);
- the elements of a small matrix product (dgemm): like the dot product.
Each ends with + 0.0: BLAS adds its sum to a zeroed output, so an exact zero is never -0.0.
`fma(a, b, c)` is a * b + c rounded once (LLVM's llvm.fma: the FMA instruction, or an exact
software fallback without one).
"""
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic, register_jitable

from ..environment.kernels import current_ned_at
from .equations import euler_rate_matrix, rotation_ned_from_body
from .jit import njit   # which also registers those three for compiled code


@intrinsic
def fma(typingctx, a, b, c):
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        double = ir.DoubleType()
        fn = builder.module.declare_intrinsic('llvm.fma', [double],
                                              ir.FunctionType(double, [double] * 3))
        return builder.call(fn, args)
    return sig, codegen


@register_jitable
def dot3(a0, a1, a2, b0, b1, b2):
    """(a0, a1, a2) . (b0, b1, b2)."""
    return fma(a2, b2, fma(a1, b1, a0 * b0)) + 0.0


@register_jitable
def dot2(a0, a1, b0, b1):
    """(a0, a1) . (b0, b1)."""
    return fma(a1, b1, a0 * b0) + 0.0


@register_jitable
def mat3_vec(A, v0, v1, v2):
    """A @ (v0, v1, v2) as a tuple, A 3x3 C-ordered."""
    return (fma(A[0, 2], v2, fma(A[0, 0], v0, A[0, 1] * v1)) + 0.0,
            fma(A[1, 2], v2, fma(A[1, 0], v0, A[1, 1] * v1)) + 0.0,
            fma(A[2, 2], v2, fma(A[2, 0], v0, A[2, 1] * v1)) + 0.0)


@register_jitable
def mat3t_vec(A, v0, v1, v2):
    """A.T @ (v0, v1, v2) as a tuple, A 3x3 C-ordered."""
    return (dot3(A[0, 0], A[1, 0], A[2, 0], v0, v1, v2),
            dot3(A[0, 1], A[1, 1], A[2, 1], v0, v1, v2),
            dot3(A[0, 2], A[1, 2], A[2, 2], v0, v1, v2))


@register_jitable
def mat4_vec(A, v0, v1, v2, v3):
    """A @ (v0, v1, v2, v3) as an array, A 4x4 C-ordered."""
    out = np.empty(4)
    for i in range(4):
        out[i] = (A[i, 0] * v0 + A[i, 2] * v2) + (A[i, 1] * v1 + A[i, 3] * v3) + 0.0
    return out


@njit
def kinematics(eta, nu):
    """d eta / dt = (R @ nu[0:3], T @ nu[3:6]) from body velocities (the 6-DOF kinematic
    equations, docs/frames-and-units.md#model-frames)."""
    R = rotation_ned_from_body(eta[3], eta[4], eta[5])
    T = euler_rate_matrix(eta[3], eta[4])
    out = np.empty(6)
    out[0], out[1], out[2] = mat3_vec(R, nu[0], nu[1], nu[2])
    out[3], out[4], out[5] = mat3_vec(T, nu[3], nu[4], nu[5])
    return out


@njit
def truth_vectors(t, x, xdot, gravity, current):
    """Specific force and velocity relative to the water (body FRD) at state x with derivative
    xdot: f = nu_dot + omega x v - R' (0, 0, g), v - R' v_c(t); `current`:
    Environment.current_terms."""
    R = rotation_ned_from_body(x[3], x[4], x[5])
    u, v, w, p, q, r = x[6], x[7], x[8], x[9], x[10], x[11]
    g0, g1, g2 = mat3t_vec(R, 0.0, 0.0, gravity)
    c = current_ned_at(t, current)
    c0, c1, c2 = mat3t_vec(R, c[0], c[1], c[2])
    out = np.empty(6)
    out[0] = xdot[6] + (q * w - r * v) - g0
    out[1] = xdot[7] + (r * u - p * w) - g1
    out[2] = xdot[8] + (p * v - q * u) - g2
    out[3], out[4], out[5] = u - c0, v - c1, w - c2
    return out


@njit
def lag_update(ad, bd, x, u, u_prev):
    """The state (2, n) of SecondOrderLag (sensors/noise.py) after one sample:
    ad @ x + bd (u + u_prev) / 2, ad (2, 2) and bd (2, 1) its discretisation."""
    n = x.shape[1]
    out = np.empty((2, n))
    for i in range(2):
        for j in range(n):
            out[i, j] = dot2(ad[i, 0], ad[i, 1], x[0, j], x[1, j]) \
                + bd[i, 0] * (0.5 * (u[j] + u_prev[j]))
    return out
