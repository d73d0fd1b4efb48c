"""Foil-height law: the thesis's gains, step and recovery symmetry, and the seaway ride (P-W2),
closed through the emulated sensors in pure Python."""
import math

import numpy as np
import pytest

from hydrofoil_loop import run
from vessel_control.laws.foil_height import FoilHeightLaw
from vessel_sim.models.base import ParameterError

FT, DEG = 0.3048, math.pi / 180
LEVEL = np.array([0.0, 0.0, -9.81456])      # specific force of a level craft in steady flight
REF = (11.5 * FT, 0.0, 0.0)


def test_nagara1974_gains_are_the_thesis_gains():
    law = FoilHeightLaw('nagara1974', dt=0.025)
    # 0.5 ft low -> forward flap +2.5 deg (K1 = 5 deg/ft); 1 deg bow up -> aft flap +98/57.3 deg
    f = law.update(0.0, 11.0 * FT, 0.0, 1.0 * DEG, LEVEL, REF)
    assert f[0] == pytest.approx(2.5 * DEG, rel=1e-9)
    assert f[1] == pytest.approx(98.0 * DEG * DEG, rel=1e-9)
    # roll 0.5 deg starboard down, held: lead-lag DC gain 1 -> starboard flap +82 deg/rad
    law = FoilHeightLaw('nagara1974', dt=0.025)
    for _ in range(400):
        f = law.update(0.0, 11.5 * FT, 0.5 * DEG, 0.0, LEVEL, REF)
    assert f[3] == pytest.approx(82.0 * DEG * 0.5 * DEG, rel=1e-6)
    assert f[2] == pytest.approx(-f[3], rel=1e-12)


def test_lead_network_follows_its_continuous_step_response():
    """(1 + 0.667 s)/(1 + 0.0667 s): step response 1 + (T1/T2 - 1) exp(-t/T2)."""
    dt = 0.005
    law = FoilHeightLaw('nagara1974', dt=dt)
    e = 0.1 * DEG
    for k in range(1, 61):
        f = law.update(0.0, 11.5 * FT, -e, 0.0, LEVEL, REF)
        t = (k - 0.5) * dt     # Tustin with a step between samples: mid-interval
        if k in (10, 30, 60):
            lead = 1.0 + (0.667 / 0.0667 - 1.0) * math.exp(-t / 0.0667)
            assert f[3] / (-82.0 * DEG * e) == pytest.approx(lead, rel=0.03)


def test_flaps_limited_to_5_deg():
    law = FoilHeightLaw('nagara1974')
    f = law.update(0.0, 5.0 * FT, 0.0, -10 * DEG, LEVEL, REF)
    assert np.all(np.abs(f) <= 5 * DEG + 1e-15) and f[0] == pytest.approx(5 * DEG)


@pytest.mark.parametrize('mode,tolerance', [('nagara1974', 0.01), ('platform', 0.05)])
def test_height_steps_up_and_down_are_mirror_images(mode, tolerance):
    """S1 (9.5 -> 11.5 ft) and S2 (11.5 -> 9.5 ft). Tolerance: the flaps saturate at +-5 deg
    around a trim deflection that is not exactly zero (plus, in `platform`, the integrator's
    memory of it), the only asymmetry of the loop."""
    up = run(mode, 10.0, initial={'down': -9.5 * FT})
    down = run(mode, 10.0, setpoint=(9.5 * FT, 0.0, 0.0))
    e_up = up['height_cg'] - 11.5 * FT
    e_down = down['height_cg'] - 9.5 * FT
    assert e_up[0] == pytest.approx(-2 * FT) and e_down[0] == pytest.approx(2 * FT)
    assert np.max(np.abs(e_up + e_down)) < tolerance * 2 * FT
    assert abs(e_up[-1]) < 0.02 * 2 * FT           # settled within 2 % in 10 s
    assert np.max(np.abs(up['flaps'][:, 0])) == pytest.approx(5 * DEG)   # the limit is reached


@pytest.mark.parametrize('mode', ['nagara1974', 'platform'])
def test_pitch_and_roll_recoveries_are_symmetric(mode):
    """S3/S4 (pitch +-2 deg) and S5/S6 (roll +-2 deg): deviations from the final attitude mirror
    each other within 10 % of the initial offset (same saturation asymmetry as above)."""
    for key in ('pitch', 'roll'):
        a = run(mode, 10.0, initial={key: 2 * DEG})
        b = run(mode, 10.0, initial={key: -2 * DEG})
        final = 0.5 * (a[key][-1] + b[key][-1])
        assert np.max(np.abs((a[key] - final) + (b[key] - final))) < 0.1 * 2 * DEG, key
        assert abs(a[key][-1] - final) < 0.1 * 2 * DEG, key     # recovered
        assert np.max(np.abs(a[key] - final)) == pytest.approx(2 * DEG, rel=0.05)


def test_platform_mode_rides_the_irregular_sea_better():
    """P-W2: ITTC sea Hs = 4 ft, Tp = 5.5 s, head sea, 200 components, seeded; 60 s, both laws
    on the same sea. The improved law lowers the RMS vertical acceleration at the CG, without
    broaching; the thesis's law is reported alongside."""
    sea = {'waves': {'type': 'irregular', 'spectrum': 'ittc', 'significant_height': 4 * FT,
                     'peak_period': 5.5, 'components': 200, 'omega_min': 0.3,
                     'omega_max': 3.0, 'direction': 0.0}}
    settle = int(5.0 / 0.025)
    rms = {}
    for mode in ('nagara1974', 'platform'):
        r = run(mode, 60.0, environment=sea, seed=2)
        rms[mode] = float(np.std(r['accel_up'][settle:]))
        if mode == 'platform':
            assert r['events'].sum() == 0
            assert np.min(r['submergence']) > 0.0
    print('RMS vertical acceleration at the CG [m/s^2]:', rms)
    assert rms['platform'] < 0.8 * rms['nagara1974']


def test_invalid_law_settings():
    for kwargs in ({'mode': 'pid'}, {'dt': 0.0}, {'dt': 2.0}, {'flap_limit': 0.0},
                   {'crossover': -1.0}, {'heave_rate': float('nan')}, {'gain_k9': 1.0}):
        with pytest.raises(ParameterError):
            FoilHeightLaw(**kwargs)
