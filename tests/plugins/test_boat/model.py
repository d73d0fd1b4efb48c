"""The test boat's equations: surge, sway and yaw of a rigid hull with linear and quadratic damping,
two thrusters whose thrust follows its demand as a first-order lag. Heave, roll and pitch stay zero
(a surface craft in calm water). Plain numpy: a plugin vessel needs no numba."""
import numpy as np
from vessel_sim.models.base import CommandField, ParameterError, VesselModel
from vessel_sim.models.thrusters import ThrusterSet
from vessel_sim.param_reader import ParamReader


def rates(t, x, p, demand):
    mass_u, mass_v, inertia_r, damping, T, low, high, tau = p
    u, v, r = x[6], x[7], x[11]
    psi = x[5]
    thrust = x[12:14]
    tau_b = T @ thrust                                     # [X, Y, N] in FRD
    du = (tau_b[0] + mass_v * v * r - (damping[0] + damping[1] * abs(u)) * u) / mass_u
    dv = (tau_b[1] - mass_u * u * r - (damping[2] + damping[3] * abs(v)) * v) / mass_v
    dr = (tau_b[2] + (mass_u - mass_v) * u * v - (damping[4] + damping[5] * abs(r)) * r) \
        / inertia_r
    dx = np.zeros(14)
    dx[0] = u * np.cos(psi) - v * np.sin(psi)
    dx[1] = u * np.sin(psi) + v * np.cos(psi)
    dx[5] = r
    dx[6], dx[7], dx[11] = du, dv, dr
    dx[12:14] = (np.clip(demand, low, high) - thrust) / tau
    return dx


def step(t, x, dt, p, demand):
    """One classical RK4 step, the demand held."""
    k1 = rates(t, x, p, demand)
    k2 = rates(t + 0.5 * dt, x + 0.5 * dt * k1, p, demand)
    k3 = rates(t + 0.5 * dt, x + 0.5 * dt * k2, p, demand)
    k4 = rates(t + dt, x + dt * k3, p, demand)
    return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


class TestBoatModel(VesselModel):
    name = 'test_boat'
    default_dt = 0.02
    command_fields = {'thrusters': CommandField(size=2, low=-500.0, high=500.0, default=0.0)}
    extra_state_names = ('thrust_port', 'thrust_starboard')
    kernels = (rates, step)

    def __init__(self, params):
        super().__init__(params)
        p = self.param
        self.thrusters = ThrusterSet(self.params.get('thrusters'), 'model.thrusters')
        if len(self.thrusters) != 2:
            raise ParameterError('model.thrusters', list(self.thrusters.names), 'two thrusters')
        lag = [ParamReader(d, f'model.thrusters.{i}.dynamics')
               for i, d in enumerate(self.thrusters.dynamics)]
        time_constant = np.array([r.number('time_constant', None, low=0.0, low_open=True)
                                  for r in lag])
        for r in lag:
            r.finish()
        damping = tuple(p(f'damping_{axis}_{kind}', 0.0) for axis in ('surge', 'sway', 'yaw')
                        for kind in ('linear', 'quadratic'))
        self.kernel_params = (p('mass_surge', 0.0, low_open=True),
                              p('mass_sway', 0.0, low_open=True),
                              p('inertia_yaw', 0.0, low_open=True), damping,
                              self.thrusters.wrench_matrix[[0, 1, 5]],    # X, Y, N
                              self.thrusters.thrust_min, self.thrusters.thrust_max,
                              time_constant)

    def kernel_args(self, cmd, env):
        return (self.kernel_params, np.asarray(cmd['thrusters'], dtype=float))

    def actuator_state(self, x, cmd):
        demand = np.asarray(cmd['thrusters'], dtype=float)
        return {'thruster_names': list(self.thrusters.names),
                'thruster_thrust': np.asarray(x[12:14], dtype=float).tolist(),
                'thruster_saturated': ((demand > self.thrusters.thrust_max) |
                                       (demand < self.thrusters.thrust_min)).tolist()}
