"""The linear heave/pitch design model of Drurey (1975), docs/submarine.md#design-model, built from
the plant's own parameter set (the `model:` section of params/submarine.yaml, SI after loading).

State x = [z, w, theta, q] (depth + down [m], body heave velocity [m/s], pitch [rad], pitch rate
[rad/s]); input u = [ds, db] (stern, fairwater planes [rad], trailing edge down positive). The
entries follow the thesis's closed-form inversion of the 2x2 acceleration matrix (L1021-1043),
with A12 over l^2 (by derivation) and a choice for the Z'q term of A21/A22:
  'corrected': U (m' + Z'q), the true linearisation of m (w_dot - u q) (the plant's)
  'thesis':    U Z'q, as the OCR'd thesis formulas show
`full` adds what the thesis's design model lacks: z_dot = w - U theta and the hydrostatic pitch
stiffness z_B B theta (through the same inverse, so it also reaches w_dot).
"""
from dataclasses import dataclass

import numpy as np

from vessel_sim.models.equations import GRAVITY
from vessel_sim.parameters import ParameterError

_COEFS = ('Zwdot', 'Zqdot', 'Mwdot', 'Mqdot', 'Zw', 'Zq', 'Mw', 'Mq', 'Zds', 'Zdb', 'Mds', 'Mdb')
ZQ_VARIANTS = ('corrected', 'thesis')


@dataclass
class HeavePitchModel:
    speed: float
    A: np.ndarray          # 4x4 design A (reduced or full)
    B: np.ndarray          # 4x2
    hydrostatic: np.ndarray  # (d w_dot/d theta, d q_dot/d theta) of the full model
    heave_force_gain: np.ndarray  # (w_dot, q_dot) per newton of downward force at the CG

    @property
    def A2(self):
        """The 2x2 [w, q] block (trim reference model)."""
        return self.A[np.ix_([1, 3], [1, 3])]

    @property
    def B2(self):
        return self.B[[1, 3], :]


def _number(params, key, low=None, high=None):
    value = params.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value) \
            or (low is not None and value <= low) or (high is not None and value > high):
        raise ParameterError(key, value, 'a finite number' if low is None else f'> {low}')
    return float(value)


def heave_pitch_model(params, speed, full=False, zq_term='corrected'):
    """Design model at forward speed `speed` [m/s] from the submarine model parameters."""
    if zq_term not in ZQ_VARIANTS:
        raise ParameterError('zq_term', zq_term, 'one of ' + ', '.join(ZQ_VARIANTS))
    if not np.isfinite(speed) or speed <= 0.0:
        raise ParameterError('speed', speed, '> 0')
    coefs = params.get('coefficients')
    if not isinstance(coefs, dict):
        raise ParameterError('coefficients', coefs, 'a mapping of primed coefficients')
    c = {k: _number(coefs, k) for k in _COEFS}
    L = _number(params, 'length', 0.0)
    rho = _number(params, 'water_density', 0.0)
    m = _number(params, 'm_prime', 0.0)
    Iy = _number(params, 'Iy_prime', 0.0)
    zB = _number(params, 'zB_prime')
    g = _number(params, 'gravity', 0.0) if 'gravity' in params else GRAVITY
    U = float(speed)

    a, d = m - c['Zwdot'], Iy - c['Mqdot']     # diagonal of the primed acceleration matrix
    det = d * a - c['Mwdot'] * c['Zqdot']     # (I'y - M'qdot)(m' - Z'wdot) - M'wdot Z'qdot
    zq = c['Zq'] + (m if zq_term == 'corrected' else 0.0)
    A11 = (d * c['Zw'] + c['Zqdot'] * c['Mw']) * U / (L * det)
    A12 = (c['Mwdot'] * c['Zw'] + a * c['Mw']) * U / (L ** 2 * det)
    A21 = (d * zq + c['Zqdot'] * c['Mq']) * U / det
    A22 = (c['Mwdot'] * zq + a * c['Mq']) * U / (L * det)
    B11 = (d * c['Zds'] + c['Zqdot'] * c['Mds']) * U ** 2 / (L * det)
    B12 = (c['Mwdot'] * c['Zds'] + a * c['Mds']) * U ** 2 / (L ** 2 * det)
    B21 = (d * c['Zdb'] + c['Zqdot'] * c['Mdb']) * U ** 2 / (L * det)
    B22 = (c['Mwdot'] * c['Zdb'] + a * c['Mdb']) * U ** 2 / (L ** 2 * det)
    m_theta = zB * m * g / L                  # z_B B sin(theta) / ((rho/2) l^5), linearised
    hydro = np.array([c['Zqdot'] * zB * m * g / det, a * m_theta / det])
    # a downward force F at the CG: F / ((rho/2) l^3) on the Z row, through the same inverse
    f = 1.0 / (0.5 * rho * L ** 3)
    heave_force = np.array([d * f / det, c['Mwdot'] / L * f / det])

    A = np.array([[0.0, 1.0, 0.0, 0.0],
                  [0.0, A11, 0.0, A21],
                  [0.0, 0.0, 0.0, 1.0],
                  [0.0, A12, 0.0, A22]])
    if full:
        A[0, 2] = -U
        A[1, 2], A[3, 2] = hydro
    B = np.array([[0.0, 0.0], [B11, B21], [0.0, 0.0], [B12, B22]])
    return HeavePitchModel(speed=U, A=A, B=B, hydrostatic=hydro, heave_force_gain=heave_force)
